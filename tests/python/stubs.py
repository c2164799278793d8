"""The defaults the .pyi stubs give, for the tests that hold them to the
library's specs. pyo3 shows a default computed from a spec as `...`, so the
stub must too (for stubtest); its docstring's "Defaults (…): k=v, …" line
then lists the value of each, and this reads both."""

import ast
from pathlib import Path

import capsize

STUBS = Path(capsize.__file__).with_name("__init__.pyi")
ROLL_STUBS = Path(capsize.__file__).with_name("roll.pyi")


def stub_defaults(path, qualname):
    """The defaults of `qualname` (a function or `Class.method`) in the
    stub at `path`, by name: the signature's literals, and for each left at
    `...` the value the docstring's "Defaults (…): k=v, …" line lists.
    Every `...` must be listed."""
    tree = ast.parse(Path(path).read_text())
    parts = qualname.split(".")
    body = tree.body
    for name in parts[:-1]:
        body = next(n for n in body if isinstance(n, ast.ClassDef) and n.name == name).body
    f = next(n for n in body if isinstance(n, ast.FunctionDef) and n.name == parts[-1])
    a = f.args
    pos = a.posonlyargs + a.args
    out = {}
    for arg, d in zip(pos[len(pos) - len(a.defaults):], a.defaults):
        out[arg.arg] = ast.literal_eval(d)
    for arg, d in zip(a.kwonlyargs, a.kw_defaults):
        if d is not None:
            out[arg.arg] = ast.literal_eval(d)
    doc = ast.get_docstring(f) or ""
    listed = {}
    if "Defaults (" in doc:
        line = " ".join(doc.split("Defaults (", 1)[1].split()).split("): ", 1)[1].rstrip(".")
        call = ast.parse("f(" + line + ")").body[0].value
        listed = {kw.arg: ast.literal_eval(kw.value) for kw in call.keywords}
    for k, v in out.items():
        if v is Ellipsis:
            assert k in listed, (qualname, k)
            out[k] = listed[k]
    return out
