"""The layout rules of issue #19, held by a test: no import circle between
the top-level modules of any crate (counted by `crate::` paths, the test
modules left out), and no source file over 800 lines outside the tests."""

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
CRATES = {
    "capsize": ROOT / "src",
    "capsize-hydro": ROOT / "crates/hydro/src",
    "capsize-roll": ROOT / "crates/roll/src",
    "capsize-cli": ROOT / "crates/cli/src",
    "capsize-py": ROOT / "crates/py/src",
}
MAX_LINES = 800


def imports(src_dir: Path) -> dict[str, set[str]]:
    """Each top-level module's `crate::X` references (X another top-level
    module), with `#[cfg(test)]` tails and comments removed."""
    mods: dict[str, set[str]] = {}
    for p in src_dir.rglob("*.rs"):
        rel = p.relative_to(src_dir)
        if rel.parts in (("lib.rs",), ("main.rs",)) or p.stem == "tests":
            continue
        top = rel.parts[0].removesuffix(".rs")
        text = p.read_text()
        text = re.sub(r"#\[cfg\(test\)\][\s\S]*", "", text)
        text = re.sub(r"//.*", "", text)
        mods.setdefault(top, set()).update(set(re.findall(r"crate::(\w+)", text)) - {top})
    return {m: {d for d in ds if d in mods} for m, ds in mods.items()}


def circles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    out: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in sorted(graph[v]):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def test_the_circle_finder_finds_a_circle():
    # The finder itself, on a graph with one circle of three and a tail.
    g = {"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}
    assert circles(g) == [["a", "b", "c"]]
    assert circles({"a": {"b"}, "b": set()}) == []


@pytest.mark.parametrize("crate", sorted(CRATES))
def test_no_import_circle(crate):
    graph = imports(CRATES[crate])
    assert graph, crate
    assert circles(graph) == [], f"{crate}: modules that import each other in a circle"


def test_no_source_file_over_800_lines():
    long = []
    for src in CRATES.values():
        for p in src.rglob("*.rs"):
            if p.stem == "tests" or "tests" in p.relative_to(src).parts:
                continue
            n = len(p.read_text().splitlines())
            if n > MAX_LINES:
                long.append(f"{p.relative_to(ROOT)}: {n}")
    assert long == []
