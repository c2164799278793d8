"""What the Python tests share: the repository root, the capsize CLI to run
beside the wheel, and the small Wigley ship file the front-end comparisons
use.

The CLI is $CAPSIZE_EXE when set (CI sets it), else the newest local release
build (`target/release/capsize`, or `target/<triple>/release/capsize` from a
build with `--target`, as CI's), else one on PATH."""

import os
import shutil
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def _exe() -> str:
    if os.environ.get("CAPSIZE_EXE"):
        return os.environ["CAPSIZE_EXE"]
    local = [p for p in [ROOT / "target/release/capsize", *ROOT.glob("target/*/release/capsize")] if p.is_file()]
    if local:
        return str(max(local, key=lambda p: p.stat().st_mtime))
    return shutil.which("capsize") or str(ROOT / "target/release/capsize")


EXE = _exe()


def require_cli() -> str:
    """The CLI, skipping the calling test when it is not built (failing it
    when $CAPSIZE_EXE names it, as in CI, so that CI never skips)."""
    import pytest

    if not Path(EXE).is_file():
        if os.environ.get("CAPSIZE_EXE"):
            pytest.fail(f"CAPSIZE_EXE={EXE} is not a file")
        pytest.skip("the capsize CLI is not built")
    return EXE

#: The second-generation criteria's box barge (two conditions, limiting KG).
SGISC_BOX = ROOT / "examples/sgisc/box.toml"

#: A small Wigley ship with its roll particulars (no [seas] or [waves]).
SMALL_WIGLEY = """name = "small Wigley"
[hull]
source = "wigley:L=100,B=10,T=6.25,D=8,nx=40,nz_below=10,nz_above=4"
[loading]
volume_m3 = 2776.741017366469
kg_m = 4.9
[roll]
inertia = { kind = "gyradius", kxx_m = 4.0, added_fraction = 0.15 }
damping = { kind = "zeta", zeta = 0.05 }
"""
