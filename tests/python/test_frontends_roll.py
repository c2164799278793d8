"""The roll runs and the basins through the three front ends: the same
request through the CLI (its JSON), Python and, where it spells one (the
ship's model), the ship file gives bitwise the same numbers (compared with
==), because all three fill the same library specs (capsize::spec's
SimulateSpec, PoincareSpec, FloquetSpec, SweepSpec, BasinSpec, IntegritySpec
and IntegrityMapSpec) and call the same run(). And the defaults of the
Python keywords, of the stubs and of the CLI's --help are the specs'."""

import csv
import inspect
import json
import subprocess

import numpy as np
import pytest

import capsize
from capsize import roll

from cli_fixtures import EXE
from stubs import ROLL_STUBS, stub_defaults

BOX = "box:L=40,B=10,D=6"
#: A small, quick grid for the basin commands (CLI options, Python keywords).
GRID_CLI = ["--nx", "9", "--nv", "7", "--cycles", "3", "--steps", "32", "--attractor-cycles", "8"]
GRID_PY = dict(nx=9, nv=7, cycles=3, steps_per_cycle=32, attractor_cycles=8)


def cli(*args):
    r = subprocess.run([EXE, *map(str, args)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return r.stdout


def cli_json(*args):
    return json.loads(cli(*args))


def json_floats(a):
    """Numbers as the CLI's JSON holds them: NaN (unknown, escaped) as null."""
    return [None if isinstance(v, float) and np.isnan(v) else v for v in a]


def defaults():
    return capsize._capsize._spec_defaults()


# ---- roll simulate ---------------------------------------------------------


def test_simulate_series_agree_bitwise(tmp_path):
    series = tmp_path / "series.json"
    args = ["--model", "cubic", "--forcing", "0.3", "--omega", "0.9", "--x0", "0.1", "--v0", "-0.05",
            "--tau0", "0.7", "--periods", "12", "--samples-per-period", "16", "--threshold", "0.4",
            "--zero-crossings"]
    c = cli_json("roll", "simulate", *args, "--json", series)
    p = roll.Model.cubic(forcing=0.3, omega=0.9).simulate(
        y0=(0.1, -0.05), tau0=0.7, periods=12.0, samples_per_period=16, thresholds=[0.4],
        zero_crossings=True)
    s = json.loads(series.read_text())
    assert s["tau"] == p["tau"].tolist() and s["x"] == p["x"].tolist() and s["xdot"] == p["xdot"].tolist()
    assert (c["tau_final"], c["x_final"], c["xdot_final"]) == (p["tau_final"], *p["y_final"])
    assert (c["steps_accepted"], c["steps_rejected"], c["rhs_evaluations"]) == (
        p["steps"], p["rejected"], p["evaluations"])
    assert [e["event"] for e in c["events"]] == [e["kind"] for e in p["events"]]
    assert [(e["tau"], e["x"], e["xdot"]) for e in c["events"]] == [
        (e["tau"], e["x"], e["xdot"]) for e in p["events"]]
    assert {"x = 0", "x = 0.4"} <= {e["kind"] for e in p["events"]}
    # The samples are T/16 apart from τ0 (an independent check of the grid).
    t = 2 * np.pi / 0.9
    assert np.allclose(np.diff(p["tau"]), t / 16, rtol=1e-9, atol=0)
    # Stroboscopic sampling, an end time, RK4 and a capsize bound: the
    # options the spec gained in the CLI agree with Python's keywords.
    more = ["--model", "escape", "--stroboscopic", "--tau-end", "40", "--rk4-steps", "50", "--x-cap", "0.9"]
    c = cli_json("roll", "simulate", *more, "--json", series)
    p = roll.Model.escape().simulate(stroboscopic=True, tau_end=40.0, rk4_steps=50, x_cap=0.9)
    assert json.loads(series.read_text())["x"] == p["x"].tolist()
    assert (c["tau_final"], c["capsized"]) == (p["tau_final"], p["stop"] != "end_time")


def test_simulate_through_the_ship_file(tmp_path):
    toml = tmp_path / "ship.toml"
    toml.write_text(f'[hull]\nsource = "{BOX}"\n[loading]\nvolume_m3 = 1200.0\nkg_m = 4.0\n'
                    '[roll]\ninertia = { kind = "period", t_phi_s = 9.0 }\n'
                    'damping = { kind = "zeta", zeta = 0.05 }\n')
    series = tmp_path / "s.json"
    hull = ["--model", "hull", "--hull", BOX, "--kg", "4", "--volume", "1200", "--forcing", "0.04", "--omega", "0.9"]
    cli("roll", "simulate", *hull, "--periods", "8", "--json", series)
    p = capsize.Ship.from_file(toml).model(forcing=0.04, omega=0.9).simulate(periods=8.0)
    assert json.loads(series.read_text())["x"] == p["x"].tolist()


# ---- roll poincare ---------------------------------------------------------


def _same_poincare(c, p):
    assert c["forcing_period"] == p["forcing_period"]
    assert c["iterations"] == len(p["points"]) - 1
    assert c["last_point"] == p["points"][-1].tolist()
    assert c["outcome"]["kind"] == p["outcome"]


def test_poincare_agrees_bitwise():
    args = ["--model", "escape", "--forcing", "0.05", "--omega", "0.85", "--x0", "0.1", "--iterations", "400"]
    c = cli_json("roll", "poincare", *args)
    m = roll.Model.escape(forcing=0.05, omega=0.85)
    p = m.poincare(y0=(0.1, 0.0), iterations=400)
    _same_poincare(c, p)
    assert p["outcome"] == "periodic" and c["outcome"]["period"] == p["period"] == 1
    o = c["outcome"]["orbit"]
    assert o["points"] == p["orbit_points"].tolist()
    assert [complex(*z) for z in o["multipliers"]] == p["multipliers"]
    assert o["monodromy"] == p["monodromy"].tolist()
    # The stable period-1 orbit of a damped ship: both multipliers inside
    # the unit circle, their product the Liouville det = e^{-2ζT}.
    t = 2 * np.pi / 0.85
    assert c["outcome"]["stable"] and all(abs(z) < 1 for z in p["multipliers"])
    assert abs(p["multipliers"][0] * p["multipliers"][1] - np.exp(-2 * 0.05 * t)) < 1e-6
    # --no-stop, --no-refine and RK4 spell stop=False, refine=False, rk4_steps.
    c = cli_json("roll", "poincare", *args, "--no-stop", "--rk4-steps", "64")
    p = m.poincare(y0=(0.1, 0.0), iterations=400, stop=False, rk4_steps=64)
    _same_poincare(c, p)
    assert c["iterations"] == 400 and p["outcome"] == "not_converged"
    c = cli_json("roll", "poincare", *args, "--no-refine")
    p = m.poincare(y0=(0.1, 0.0), iterations=400, refine=False)
    _same_poincare(c, p)
    assert c["outcome"]["orbit"] is None and "multipliers" not in p


# ---- roll floquet ----------------------------------------------------------


def test_floquet_agrees_bitwise():
    m = roll.Model.escape(forcing=0.05, omega=0.85)
    orbit = m.poincare(iterations=400)["orbit_points"][0]
    x0, v0 = map(float, orbit)
    c = cli_json("roll", "floquet", "--forcing", "0.05", "--omega", "0.85", "--x0", repr(x0), "--v0", repr(v0),
                 "--n", "2")
    mu, mono = m.floquet((x0, v0), n=2)
    assert [complex(*z) for z in c["multipliers"]] == mu
    assert c["monodromy"] == mono.tolist()
    assert (c["periods"], c["y0"]) == (2, [x0, v0])
    # Over two periods of a period-1 orbit the multipliers are the squares
    # of the one-period ones (the orbit from poincare, refined there).
    mu1, _ = m.floquet((x0, v0), n=1)
    assert sorted(abs(z) for z in mu) == pytest.approx(sorted(abs(z) ** 2 for z in mu1), rel=1e-6)


# ---- roll sweep ------------------------------------------------------------


def test_sweep_agrees_bitwise(tmp_path):
    out = tmp_path / "sweep.json"
    a, b, n = 0.02, 0.08, 4
    args = ["--model", "escape", "--omega", "0.85", "--param", "forcing", "--from", a, "--to", b, "--steps", n,
            "--direction", "both", "--transient", "60", "--record", "6", "--max-period", "4",
            "--convergence", "1e-5"]
    summary = cli_json("roll", "sweep", *args, "--json", out)
    c = json.loads(out.read_text())
    # The values a + (b − a)·i/(n − 1), computed here.
    values = [a + (b - a) * i / (n - 1) for i in range(n)]
    p = roll.Model.escape(omega=0.85).sweep(values, parameter="forcing", direction="both", transient=60,
                                            record=6, max_period=4, convergence=1e-5)
    assert [q["value"] for q in c["points"]] == p["value"].tolist()
    assert sorted(set(p["value"].tolist())) == values
    assert [q["up"] for q in c["points"]] == p["up"].tolist()
    assert [q["amplitude"] for q in c["points"]] == json_floats(p["amplitude"].tolist())
    assert any(q["escaped"] for q in c["points"]) and not all(q["escaped"] for q in c["points"])
    assert [q["period"] or 0 for q in c["points"]] == p["period"].tolist()
    assert [q["points"] for q in c["points"]] == [s.tolist() for s in p["points"]]
    assert summary["values"] == n
    # The parameter and direction by the spec's names, RK4 on both sides.
    c = cli_json("roll", "sweep", "--param", "omega", "--from", "0.8", "--to", "0.9", "--steps", "2",
                 "--direction", "up", "--transient", "20", "--record", "3", "--rk4-steps", "40", "--json", out)
    p = roll.Model.escape().sweep([0.8, 0.9], parameter="omega", direction="up", transient=20, record=3,
                                  rk4_steps=40)
    assert [q["amplitude"] for q in json.loads(out.read_text())["points"]] == json_floats(p["amplitude"].tolist())


# ---- basin, integrity, integrity-map ---------------------------------------


def _classes(path):
    with open(path) as f:
        return [int(float(r["class"])) for r in csv.DictReader(f)]


def _same_basin(summary, b):
    for k in ("safe_fraction", "gim", "lim", "lim_normalized"):
        assert summary[k] == getattr(b, k), k
    assert summary["attractor"] == (list(b.attractor) if b.attractor else None)
    assert summary["capsize_bounds"] == list(b.bounds)


def test_basin_agrees_bitwise(tmp_path):
    js, grid = tmp_path / "basin.json", tmp_path / "grid.csv"
    opts = ["--forcing", "0.07", "--omega", "0.85", "--psi0", "30", "--x-range", "-0.9,1.1", "--v-range", "-0.8,0.8"]
    cli("basin", *opts, *GRID_CLI, "--json", js, "--grid-csv", grid)
    m = roll.Model.escape(forcing=0.07, omega=0.85, psi0_deg=30.0)
    b = roll.basin(m, x_range=(-0.9, 1.1), v_range=(-0.8, 0.8), **GRID_PY)
    s = json.loads(js.read_text())
    _same_basin(s, b)
    assert _classes(grid) == b.classes.ravel().tolist()
    # ψ0 from the model or from the keyword: the same basin.
    b2 = roll.basin(roll.Model.escape(forcing=0.07, omega=0.85), psi0_deg=30.0,
                    x_range=(-0.9, 1.1), v_range=(-0.8, 0.8), **GRID_PY)
    assert b2.classes.tolist() == b.classes.tolist()
    # The adaptive integrator and explicit bounds.
    more = ["--rtol", "1e-7", "--x-cap", "-1.5,1.3"]
    cli("basin", *opts, *GRID_CLI, *more, "--json", js)
    b = roll.basin(m, x_range=(-0.9, 1.1), v_range=(-0.8, 0.8), rtol=1e-7, x_cap=(-1.5, 1.3), **GRID_PY)
    _same_basin(json.loads(js.read_text()), b)
    assert b.bounds == (-1.5, 1.3)


def test_basin_through_the_ship_file(tmp_path):
    toml = tmp_path / "ship.toml"
    toml.write_text(f'[hull]\nsource = "{BOX}"\n[loading]\nvolume_m3 = 1200.0\nkg_m = 4.0\n'
                    '[roll]\ninertia = { kind = "period", t_phi_s = 9.0 }\n'
                    'damping = { kind = "zeta", zeta = 0.05 }\n')
    js = tmp_path / "basin.json"
    hull = ["--model", "hull", "--hull", BOX, "--kg", "4", "--volume", "1200", "--forcing", "0.05", "--omega", "0.9"]
    cli("basin", *hull, *GRID_CLI, "--json", js)
    b = roll.basin(capsize.Ship.from_file(toml).model(forcing=0.05, omega=0.9), **GRID_PY)
    _same_basin(json.loads(js.read_text()), b)


def test_integrity_curve_agrees_bitwise(tmp_path):
    out = tmp_path / "curve"
    cli("integrity", "--omega", "0.85", "--forcing", "0:0.08:0.04", *GRID_CLI, "--out", out)
    c = json.loads((tmp_path / "curve.json").read_text())
    f = capsize.parse_range("0:0.08:0.04")
    p = roll.integrity_curve(roll.Model.escape(omega=0.85), f, **GRID_PY)
    assert [q["f"] for q in c["points"]] == p["f"].tolist() == f
    for k in ("gim", "lim", "lim_normalized", "safe_fraction"):
        assert [q[k] for q in c["points"]] == p[k].tolist(), k
    # At F = 0 the basin is its own reference: GIM = 1.
    assert p["gim"][0] == 1.0
    # Python's store of the same request is the CLI's (the same spec, the
    # same header): it opens as finished.
    s = roll.IntegrityStore(tmp_path / "curve.jsonl", roll.Model.escape(omega=0.85), [0.85], f, map=False,
                            **GRID_PY)
    assert len(s) == s.total == 3
    assert s.result()["gim"].tolist() == p["gim"].tolist()


def test_integrity_map_agrees_bitwise(tmp_path):
    out = tmp_path / "map"
    cli("integrity-map", "--omega", "0.8,0.9", "--forcing", "0,0.06", *GRID_CLI, "--out", out)
    c = json.loads((tmp_path / "map.json").read_text())
    omegas, forcings = [0.8, 0.9], [0.0, 0.06]
    p = roll.integrity_map(roll.Model.escape(), omegas, forcings, **GRID_PY)
    gim = np.full((2, 2), np.nan)
    for q in c["points"]:
        gim[q["i_f"], q["i_omega"]] = q["gim"]
    assert gim.tolist() == p["gim"].tolist()
    s = roll.IntegrityStore(tmp_path / "map.jsonl", roll.Model.escape(), omegas, forcings, **GRID_PY)
    assert len(s) == s.total == 4


# ---- the defaults ----------------------------------------------------------


def _as_python(v):
    return tuple(v) if isinstance(v, list) else v


MINE = ("Model.simulate", "Model.poincare", "Model.floquet", "Model.sweep", "basin", "integrity_curve",
        "integrity_map", "IntegrityStore.__new__")


def test_the_stubs_defaults_are_the_specs():
    d = defaults()
    stubs = {name: stub_defaults(ROLL_STUBS, name) for name in MINE}
    for name in MINE:
        assert Ellipsis not in stubs[name].values(), name
    run = d["simulate"]["run"]
    runk = dict(rtol=run["rtol"], atol=run["atol"], rk4_steps=run["rk4_steps"], capsize=run["capsize"],
                x_cap=run["x_cap"])
    sim = stubs["Model.simulate"]
    want = dict(d["simulate"], **runk)
    del want["run"]
    for k, v in sim.items():
        assert v == _as_python(want[k]) or (k == "thresholds" and list(v) == want[k]), k
    for name, spec in (("poincare", "poincare"), ("sweep", "sweep")):
        want = dict(d[spec], **runk)
        del want["run"]
        for k, v in stubs["Model." + name].items():
            assert v == _as_python(want[k]), (name, k)
    for k, v in stubs["Model.floquet"].items():
        assert v == d["floquet"][k], k
    grids = {"basin": d["basin"], "integrity_curve": d["integrity"]["grid"],
             "integrity_map": d["integrity_map"]["grid"], "IntegrityStore.__new__": d["integrity_map"]["grid"]}
    for name, grid in grids.items():
        k = stubs[name]
        assert set(k) >= {"nx", "nv", "cycles", "steps_per_cycle", "atol", "attractor_cycles"}, name
        for key, v in k.items():
            if key != "map":
                assert v == _as_python(grid[key]), (name, key)
    assert d["integrity_map"]["grid"]["nx"] < d["basin"]["nx"]


def test_pythons_runtime_defaults_are_the_specs():
    # Calling with no keywords is calling with the spec's values spelled
    # out: the same bits.
    d = defaults()
    m = roll.Model.escape()
    run = {k: d["simulate"]["run"][k] for k in ("rtol", "atol", "rk4_steps", "capsize", "x_cap")}
    s = {k: _as_python(v) for k, v in d["simulate"].items() if k != "run"}
    assert m.simulate()["x"].tolist() == m.simulate(**s, **run)["x"].tolist()
    pk = {k: _as_python(v) for k, v in d["poincare"].items() if k != "run"}
    assert m.poincare()["points"].tolist() == m.poincare(**pk, **run)["points"].tolist()
    fk = {k: _as_python(v) for k, v in d["floquet"].items()}
    assert m.floquet((0.01, 0.0))[1].tolist() == m.floquet(**dict(fk, y0=(0.01, 0.0)))[1].tolist()
    sk = {k: _as_python(v) for k, v in d["sweep"].items() if k not in ("run", "values")}
    assert m.sweep([0.05])["amplitude"].tolist() == m.sweep([0.05], **sk, **run)["amplitude"].tolist()
    # Where inspect shows a default literally, it is the spec's.
    for f, spec in ((m.simulate, d["simulate"]), (m.poincare, d["poincare"]), (roll.basin, d["basin"])):
        for k, p in inspect.signature(f).parameters.items():
            if p.default not in (inspect.Parameter.empty, Ellipsis, None) and k in spec:
                assert p.default == _as_python(spec[k]), (f, k)


def _rust(v):
    """A number as Rust's Display writes it (clap's [default: …])."""
    if isinstance(v, bool) or isinstance(v, int):
        return str(v).lower()
    return np.format_float_positional(v, trim="-")


def _help(*cmd):
    return subprocess.run([EXE, *cmd, "--help"], capture_output=True, text=True, check=True).stdout


def _option(help_text, flag):
    """The help of option --flag: its line and the lines below it up to the
    next option, joined."""
    lines = help_text.splitlines()
    for i, line in enumerate(lines):
        if line.strip().split(" ")[0] == f"--{flag}":
            text = [line]
            for more in lines[i + 1:]:
                if more.strip().startswith("-"):
                    break
                text.append(more)
            return " ".join(" ".join(text).split())
    raise AssertionError(f"no --{flag} in the help")


@pytest.mark.parametrize(
    "cmd, spec, flags",
    [
        (["roll", "simulate"], "simulate", {"periods": "periods", "samples-per-period": "samples_per_period"}),
        (["roll", "poincare"], "poincare", {"iterations": "iterations", "max-period": "max_period",
                                            "convergence": "convergence"}),
        (["roll", "floquet"], "floquet", {"n": "n", "rtol": "rtol", "atol": "atol"}),
        (["roll", "sweep"], "sweep", {"transient": "transient", "record": "record", "param": "parameter",
                                      "direction": "direction", "max-period": "max_period"}),
        (["basin"], "basin", {"nx": "nx", "nv": "nv", "cycles": "cycles", "steps": "steps_per_cycle",
                              "attractor-cycles": "attractor_cycles", "atol": "atol"}),
    ],
)
def test_the_clis_help_shows_the_specs_defaults(cmd, spec, flags):
    h = _help(*cmd)
    d = defaults()[spec]
    for flag, key in flags.items():
        v = d[key]
        shown = v if isinstance(v, str) else _rust(v)
        assert f"[default: {shown}]" in _option(h, flag), (flag, shown)
    if spec in ("simulate", "poincare", "sweep"):
        for flag in ("rtol", "atol"):
            assert f"[default: {_rust(d['run'][flag])}]" in _option(h, flag), flag


def test_the_sweeps_help_shows_their_specs_defaults():
    d = defaults()
    assert f"[default: {d['integrity']['forcings']}]" in _option(_help("integrity"), "forcing")
    h = _help("integrity-map")
    m = d["integrity_map"]
    assert f"[default: {m['omegas']}]" in _option(h, "omega")
    assert f"[default: {m['forcings']}]" in _option(h, "forcing")
    assert f"[default: {m['grid']['nx']}]" in _option(h, "nx")
    assert f"[default: {d['basin']['nx']}]" in _option(_help("integrity"), "nx")
