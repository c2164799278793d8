"""capsize.booklet and ships in loading conditions from Python."""

from __future__ import annotations

import pickle
from pathlib import Path

import numpy as np
import pytest

import capsize

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "wigley_booklet.toml"


@pytest.fixture(scope="module")
def booklet():
    return capsize.booklet(EXAMPLE)


def test_booklet_pages_hold_numpy_curves(booklet):
    pages = booklet["pages"]
    assert [p["condition"]["name"] for p in pages] == [
        "Ballast",
        "Full load departure",
        "Full load arrival",
        "Deck cargo",
    ]
    for p in pages:
        gz = p["gz"]
        assert isinstance(gz["heels_deg"], np.ndarray) and gz["heels_deg"].dtype == float
        assert gz["heels_deg"].shape == gz["gz_m"].shape
        assert gz["heels_deg"][0] == 0.0 and abs(gz["gz_m"][0]) < 1e-9
        # Liquids moving or frozen at KG_fluid: the same slope at the origin.
        h = gz["heels_deg"][1]
        slope = gz["gz_m"][1] / np.radians(h)
        slope_c = p["gz_conventional"]["gz_m"][1] / np.radians(h)
        assert abs(slope - slope_c) < 1e-2 * abs(p["gm_m"])
        assert abs(p["gm_m"] - p["gm_conventional_m"]) < 1e-2
        kn = p["kn"]["kn_m"]
        assert kn.shape == (len(p["kn"]["displacements_t"]), len(p["kn"]["heels_deg"]))
        c = p["condition"]
        assert c["kg_fluid_m"] == pytest.approx(c["g_m"][2] + c["fsm_t_m"] / c["displacement_t"])
        assert p["pass"] == (
            all(k["pass"] for k in p["criteria"]) and (p["weather"] is None or p["weather"]["code"]["pass"])
        )


def test_a_ship_in_a_loading_condition(booklet):
    ship = capsize.Ship.from_file(EXAMPLE, condition="Deck cargo")
    page = booklet["pages"][3]
    assert ship.displacement == pytest.approx(page["condition"]["displacement_t"], rel=1e-12)
    r = ship.restoring("fixed")
    # GM_T upright with the liquids moving, as in the booklet.
    assert r["gm_m"] == pytest.approx(page["gm_m"], abs=1e-9)
    with pytest.raises(TypeError, match="liquids"):
        pickle.dumps(ship)
    # The first condition by default.
    first = capsize.Ship.from_file(EXAMPLE)
    assert first.displacement == pytest.approx(booklet["pages"][0]["condition"]["displacement_t"])


def test_bad_files_and_names_raise_clear_errors(tmp_path):
    with pytest.raises(ValueError, match="no loading condition named"):
        capsize.Ship.from_file(EXAMPLE, condition="Nope")
    bad = tmp_path / "bad.toml"
    bad.write_text(EXAMPLE.read_text().replace("percent = 98.0", "percent = -3.0"))
    with pytest.raises(ValueError, match="0 to 100"):
        capsize.booklet(bad)
    with pytest.raises(OSError, match="cannot read"):
        capsize.booklet(tmp_path / "missing.toml")
