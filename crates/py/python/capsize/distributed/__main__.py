"""``python -m capsize.distributed integrity-map|integrity ...``: the CLI's
``capsize integrity-map`` and ``capsize integrity`` on a Dask cluster.

The options are the CLI's (model, grid, ``--omega`` / ``--forcing`` ranges,
``--out PREFIX``), plus ``--scheduler tcp://HOST:8786`` or ``--workers N``
(a LocalCluster here; neither: in this process) and ``--points-per-task``.
Results stream into the CLI's resumable PREFIX.jsonl, so either tool
resumes a run of the other; run ``capsize integrity-map`` with the same
options afterwards for PREFIX.csv, .json and .png (it computes nothing when
the store is complete). Errors print one line ``capsize: error: ...`` and
exit 1.
"""

from __future__ import annotations

import argparse
import json
import sys
from typing import List, Optional, Sequence

from . import connect, integrity_curve, integrity_map
from .. import Hull, RHO_SEA, _capsize
from .. import roll


def parse_range(s: str) -> List[float]:
    """``start:stop:step`` (inclusive) or ``a,b,c``, read by the CLI's own
    parser (the same values bit for bit: they key the store)."""
    return _capsize.parse_range(s)


def _pair(name: str):
    def parse(s: str):
        v = [float(t) for t in s.split(",")]
        if len(v) != 2:
            raise argparse.ArgumentTypeError(f"{name} takes two values min,max, got {len(v)}")
        return (v[0], v[1])

    return parse


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="python -m capsize.distributed",
        description="capsize integrity-map / integrity on a Dask cluster (same options and store)",
    )
    sub = p.add_subparsers(dest="command", required=True)
    for name, helptext in [("integrity-map", "the integrity map GIM over (Omega, F)"),
                           ("integrity", "the integrity curve GIM, LIM against F at fixed Omega")]:
        c = sub.add_parser(name, help=helptext)
        m = c.add_argument_group("model (as capsize's --model ...)")
        m.add_argument("--model", choices=["escape", "cubic", "seventh", "poly", "hull"], default="escape")
        m.add_argument("--a1", type=float, default=1.5)
        m.add_argument("--a2", type=float, default=1.0)
        m.add_argument("--coeffs", type=lambda s: [float(t) for t in s.split(",") if t.strip()], default=[])
        m.add_argument("--hull")
        m.add_argument("--kg", type=float)
        m.add_argument("--volume", type=float)
        m.add_argument("--mass", type=float)
        m.add_argument("--lcg", type=float, default=0.0)
        m.add_argument("--trim-axis", default="fixed")
        m.add_argument("--zeta", type=float, default=0.05)
        m.add_argument("--d2", type=float, default=0.0)
        m.add_argument("--d3", type=float, default=0.0)
        m.add_argument("--bias", type=float, default=0.0)
        m.add_argument("--psi0", type=float, default=0.0)
        if name == "integrity-map":
            m.add_argument("--model-forcing", type=float, default=0.06)
            m.add_argument("--model-omega", type=float, default=0.85)
            c.add_argument("--omega", default="0.6:1.2:0.05", help="Omega values start:stop:step or a,b,c")
            c.add_argument("--forcing", default="0:0.12:0.01", help="F values start:stop:step or a,b,c")
            c.add_argument("--out", default="integrity_map")
        else:
            m.add_argument("--model-forcing", type=float, default=0.06)
            m.add_argument("--omega", dest="model_omega", type=float, default=0.85)
            c.add_argument("--forcing", default="0:0.1:0.0025", help="F values start:stop:step or a,b,c")
            c.add_argument("--out", default="integrity")
        g = c.add_argument_group("grid (as capsize's)")
        g.add_argument("--x-range", type=_pair("--x-range"), default=(-1.0, 1.2))
        g.add_argument("--v-range", type=_pair("--v-range"), default=(-1.0, 1.0))
        g.add_argument("--nx", type=int, default=501)
        g.add_argument("--nv", type=int, default=501)
        g.add_argument("--cycles", type=int, default=16)
        g.add_argument("--steps", type=int, default=64)
        g.add_argument("--rtol", type=float)
        g.add_argument("--atol", type=float, default=1e-10)
        g.add_argument("--x-cap", type=_pair("--x-cap"))
        g.add_argument("--attractor-cycles", type=int, default=200)
        d = c.add_argument_group("cluster")
        d.add_argument("--scheduler", help="a Dask scheduler address, e.g. tcp://HOST:8786")
        d.add_argument("--workers", type=int, help="start a LocalCluster of N single-threaded workers")
        d.add_argument("--points-per-task", type=int)
        d.add_argument("--timeout", type=float, default=10.0, help="seconds to reach the scheduler")
    return p


def _model(a: argparse.Namespace) -> "roll.Model":
    kw = dict(zeta=a.zeta, forcing=a.model_forcing, omega=a.model_omega, psi0_deg=a.psi0,
              bias=a.bias, d2=a.d2, d3=a.d3)
    if a.model == "escape":
        return roll.Model.escape(**kw)
    if a.model == "cubic":
        return roll.Model.cubic(**kw)
    if a.model == "seventh":
        return roll.Model.seventh_order(a.a1, a.a2, **kw)
    if a.model == "poly":
        if not a.coeffs:
            raise ValueError("--model poly needs --coeffs c0,c1,...")
        return roll.Model.polynomial(a.coeffs, **kw)
    if a.hull is None:
        raise ValueError("--model hull needs --hull")
    if a.kg is None:
        raise ValueError("--model hull needs --kg (metres)")
    if (a.volume is None) == (a.mass is None):
        raise ValueError("--model hull needs one of --volume (m3) or --mass (t)")
    return roll.Model.from_hull(Hull.from_spec(a.hull), kg=a.kg, volume=a.volume,
                                displacement=a.mass, lcg=a.lcg, axis=a.trim_axis, rho=RHO_SEA, **kw)


def main(argv: Optional[Sequence[str]] = None) -> int:
    a = _parser().parse_args(argv)
    client = None
    try:
        if a.scheduler is not None and a.workers is not None:
            raise ValueError("give one of --scheduler or --workers")
        model = _model(a)
        forcings = parse_range(a.forcing)
        store = a.out + ".jsonl"
        grid = dict(x_range=a.x_range, v_range=a.v_range, nx=a.nx, nv=a.nv, cycles=a.cycles,
                    steps_per_cycle=a.steps, rtol=a.rtol, atol=a.atol, x_cap=a.x_cap,
                    attractor_cycles=a.attractor_cycles)
        if a.scheduler is not None or a.workers is not None:
            client = connect(a.scheduler, workers=a.workers, timeout=a.timeout)

        def progress(done: int, total: int) -> None:
            print(f"\r{a.command}: {done}/{total} points", end="", file=sys.stderr, flush=True)

        if a.command == "integrity-map":
            r = integrity_map(model, parse_range(a.omega), forcings, client=client, store=store,
                              points_per_task=a.points_per_task, progress=progress, **grid)
        else:
            r = integrity_curve(model, forcings, client=client, store=store,
                                points_per_task=a.points_per_task, progress=progress, **grid)
        print(file=sys.stderr)
        print(json.dumps({"store": store, "points": int(r["gim"].size),
                          "gim_min": float(r["gim"].min()), "gim_max": float(r["gim"].max())}))
        print(f"capsize: wrote {store}; `capsize {a.command}` with the same options writes "
              f"{a.out}.{{csv,json,png}} from it", file=sys.stderr)
        return 0
    except KeyboardInterrupt:
        print(f"\ncapsize: error: interrupted; the points done are saved in {a.out}.jsonl; "
              "run the same command again to resume", file=sys.stderr)
        return 1
    except (ValueError, OSError, RuntimeError) as e:
        print(f"\ncapsize: error: {e}", file=sys.stderr)
        return 1
    finally:
        if client is not None:
            cluster = getattr(client, "cluster", None)
            client.close()
            if cluster is not None and a.workers is not None:
                cluster.close()


if __name__ == "__main__":
    sys.exit(main())
