"""capsize.booklet and ships in loading conditions from Python."""

from __future__ import annotations

import pickle
from pathlib import Path

import numpy as np
import pytest

import capsize

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "wigley_booklet.toml"


# The pages do not depend on the limiting KG curve (test_booklet_html and the
# trial ship's tests check it): the booklets here skip it.
PAGES_ONLY = EXAMPLE.read_text().replace("[booklet]\n", "[booklet]\nlimiting_kg = false\n")
assert "limiting_kg = false" in PAGES_ONLY


@pytest.fixture(scope="module")
def booklet(tmp_path_factory):
    path = tmp_path_factory.mktemp("booklet") / "pages.toml"
    path.write_text(PAGES_ONLY)
    return capsize.booklet(path)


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
    # It pickles with its tanks: the same curve, bit for bit.
    back = pickle.loads(pickle.dumps(ship))
    assert back.has_liquids and back.condition == "Deck cargo"
    assert back.restoring("fixed")["gz_m"].tobytes() == r["gz_m"].tobytes()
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


LOLL = """
[[conditions]]
name = "Deck cargo high"
items = [{ name = "deck cargo", mass_t = 80.0, x_m = 0.0, z_m = 10.0 }]
"""

AWASH = """
[[conditions]]
name = "Stern awash"
items = [{ name = "aft block", mass_t = 600.0, x_m = -42.0, z_m = 4.0 }]
"""


def test_every_condition_gets_its_page_with_a_tcg_a_negative_gm_and_the_deck_awash(tmp_path):
    listed = PAGES_ONLY.replace("lcg_m = -2.0\n", "lcg_m = -2.0\ntcg_m = 0.05\n")
    assert "tcg_m" in listed
    four = tmp_path / "four.toml"
    four.write_text(listed)
    six = tmp_path / "six.toml"
    six.write_text(listed + LOLL + AWASH)
    alone = capsize.booklet(four)["pages"]
    pages = capsize.booklet(six)["pages"]
    assert [p["condition"]["name"] for p in pages[4:]] == ["Deck cargo high", "Stern awash"]
    # The first four are the same with or without the two failing ones.
    for a, p in zip(alone, pages[:4]):
        assert a["pass"] == p["pass"]
        assert [c["actual"] for c in a["criteria"]] == [c["actual"] for c in p["criteria"]]
    for p in pages:
        # The lightship's TCG lists every condition to port.
        assert p["list_deg"] > 0.0 and p["judged_side"] == 1.0
        st = p["gz_starboard"]
        assert isinstance(st["gz_m"], np.ndarray) and st["heels_deg"][0] == -90.0 and st["heels_deg"][-1] == 0.0
        # The list lies where the table's GZ changes sign (to the table's
        # resolution, by linear interpolation here).
        h, g = p["gz"]["heels_deg"], p["gz"]["gz_m"]
        k = int(np.argmax(g >= 0.0))
        root = h[k - 1] - g[k - 1] * (h[k] - h[k - 1]) / (g[k] - g[k - 1])
        assert abs(p["list_deg"] - root) < 0.05
    # Computed, not mirrored: with G at y_G the curve is not odd,
    # GZ(φ) + GZ(−φ) = −2·y_G·cos φ (the waterplanes do not depend on y_G).
    p = pages[0]
    y_g = p["condition"]["g_m"][1]
    assert y_g == pytest.approx(1200.0 * 0.05 / p["condition"]["displacement_t"], rel=1e-12)
    st = p["gz_starboard"]["gz_m"][::-1]  # 0, −1, −2, ... degrees
    for deg in (5, 10, 20):
        defect = p["gz"]["gz_m"][deg] + st[deg]
        assert defect == pytest.approx(-2.0 * y_g * np.cos(np.radians(deg)), rel=1e-3)
    w = p["weather"]
    assert w["other_side"] is not None and not w["code"]["curve_mirrored"]
    assert w["code"]["intercepts_exact"]
    # Negative GM: a FAIL page with the angle of loll, 2.3 not assessed.
    loll = pages[4]
    assert not loll["pass"] and loll["gm_m"] < 0.0
    assert loll["angle_of_loll_deg"] == loll["list_deg"] > 0.0
    why = " ".join(loll["failures"])
    assert "lolls to" in why and "not assessed" in why
    assert loll["weather"] is None
    # The stern under water: the negative freeboard in words.
    awash = pages[5]
    assert not awash["pass"] and awash["freeboard_m"] < 0.0
    assert f"{awash['freeboard_m']:.4f} m" in " ".join(awash["failures"])
