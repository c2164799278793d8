"""capsize against navaltoolbox on the same box barge, tank and loading.

The case (see navaltoolbox_reference.py): a box barge 100 × 10 × 8 m from
an STL, lightship 2000 t at (50, 0, 4.0), one box tank 20 × 8 × 3 m filled
50 % with fluid of 1.0 t/m³, sea water 1.025 t/m³. Both tools move the
liquid with the heel and balance the trim (navaltoolbox's free trim is
closest to capsize's x' axis; here the loading is symmetric fore and aft,
so the trim stays zero).

Both are also held against an independent 2-D computation of the sections
(the barge and tank are prisms and nothing trims): Sutherland–Hodgman
clipping of the hull's and the tank's rectangles at the areas of the
displacement and of the liquid.

The differences, explained:
- tank fluid mass, centre, FSM: identical;
- KG_fluid and GM: navaltoolbox's hydrostatics stop at a loose draught
  (2.18555 m against the exact 2.185366 m), so its Δ and FSM/Δ are off by
  the same relative amount; capsize is exact;
- GZ to 20°: identical to 1e-12 m;
- GZ from 25° to 45°: navaltoolbox's liquid differs by up to 1.2e-4 m once
  the free surface meets the tank's top and bottom (from 20.56°);
- GZ from 50°: navaltoolbox's hull differs once the deck edge is immersed
  (49.3°), by 0.037 m at 60°, with or without the tank.
capsize agrees with the 2-D sections to 1e-10 m at every heel.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).parent))
import navaltoolbox_reference as ref  # noqa: E402

import capsize  # noqa: E402


def _clip(poly, n, c):
    out = []
    for i, p in enumerate(poly):
        q = poly[(i + 1) % len(poly)]
        fp = n[0] * p[0] + n[1] * p[1] - c
        fq = n[0] * q[0] + n[1] * q[1] - c
        if fp <= 0:
            out.append(p)
        if (fp < 0 < fq) or (fq < 0 < fp):
            t = fp / (fp - fq)
            out.append((p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])))
    return out


def _area_centroid(poly):
    a = cx = cy = 0.0
    for i, (x0, y0) in enumerate(poly):
        x1, y1 = poly[(i + 1) % len(poly)]
        cr = x0 * y1 - x1 * y0
        a += cr
        cx += (x0 + x1) * cr
        cy += (y0 + y1) * cr
    a /= 2.0
    return a, (cx / (6.0 * a), cy / (6.0 * a))


def _centroid_at_area(poly, n, target):
    vals = [n[0] * p[0] + n[1] * p[1] for p in poly]
    lo, hi = min(vals), max(vals)
    for _ in range(200):
        m = 0.5 * (lo + hi)
        if _area_centroid(_clip(poly, n, m))[0] < target:
            lo = m
        else:
            hi = m
    return _area_centroid(_clip(poly, n, 0.5 * (lo + hi)))[1]


def _gz_sections(heel_deg: float) -> float:
    """GZ (m) of the case from its (y, z) sections; heel to port positive."""
    x0, x1, y0, y1, z0, z1 = ref.TANK
    tank = [(y0, z0), (y1, z0), (y1, z1), (y0, z1)]
    b2 = ref.B / 2
    hull = [(-b2, 0.0), (b2, 0.0), (b2, ref.D), (-b2, ref.D)]
    fluid_area = (y1 - y0) * (z1 - z0) * ref.FILL_PERCENT / 100
    m_fluid = ref.RHO_FLUID * fluid_area * (x1 - x0)
    delta = ref.LIGHTSHIP_T + m_fluid
    f = math.radians(heel_deg)
    n = (-math.sin(f), math.cos(f))
    eta = (math.cos(f), math.sin(f))
    b = _centroid_at_area(hull, n, delta / ref.RHO_SEA / ref.L)
    c = _centroid_at_area(tank, n, fluid_area)
    g = (m_fluid * c[0] / delta, (ref.LIGHTSHIP_T * ref.KG_LIGHT + m_fluid * c[1]) / delta)
    return (b[0] - g[0]) * eta[0] + (b[1] - g[1]) * eta[1]


@pytest.fixture(scope="module")
def both(tmp_path_factory):
    ntb = pytest.importorskip("navaltoolbox")
    assert ntb is not None
    d = tmp_path_factory.mktemp("ntb")
    stl = ref.write_box_stl(d / "box.stl")
    x0, x1, y0, y1, z0, z1 = ref.TANK
    ship = d / "barge.toml"
    ship.write_text(
        f"""
name = "box barge"
[hull]
source = "{stl}"
rho = {ref.RHO_SEA}
[lightship]
mass_t = {ref.LIGHTSHIP_T}
kg_m = {ref.KG_LIGHT}
lcg_m = {ref.LCG_LIGHT}
[[tanks]]
name = "T1"
shape = "box:L={x1 - x0},B={y1 - y0},D={z1 - z0}@at={(x0 + x1) / 2},{(y0 + y1) / 2},{z0}"
density_t_m3 = {ref.RHO_FLUID}
[booklet]
axis = "x"
max_heel_deg = 60.0
heel_step_deg = 5.0
kn_heels_deg = [10.0]
[[conditions]]
name = "tank 50%"
tanks = [{{ tank = "T1", percent = {ref.FILL_PERCENT} }}]
"""
    )
    return capsize.booklet(ship)["pages"][0], ref.reference(stl)


def test_tank_fluid_and_free_surface_moment_agree(both):
    page, nt = both
    tank = page["condition"]["tanks"][0]
    assert tank["mass_t"] == pytest.approx(nt["tank_fluid_mass_t"], rel=1e-12)
    assert np.allclose(tank["centre_m"], nt["tank_fluid_centre_m"], atol=1e-12)
    assert tank["fsm_t_m"] == pytest.approx(nt["tank_fsm_tm"], rel=1e-12)
    assert page["condition"]["displacement_t"] == pytest.approx(nt["displacement_t"], rel=1e-12)


def test_corrected_kg_and_gm_differ_only_by_navaltoolbox_draught(both):
    page, nt = both
    c = page["condition"]
    delta = c["displacement_t"]
    # capsize: KG_fluid = KG + FSM/Δ exactly.
    assert c["kg_fluid_m"] == pytest.approx(c["g_m"][2] + c["fsm_t_m"] / delta, abs=1e-13)
    # navaltoolbox divides FSM by the Δ of its loose draught T': the same
    # relative error as T'/T.
    t_exact = delta / ref.RHO_SEA / (ref.L * ref.B)
    assert page["equilibrium"]["draft_m"] == pytest.approx(t_exact, abs=1e-12)
    implied_delta = c["fsm_t_m"] / nt["fsc_m"]
    assert implied_delta / delta == pytest.approx(nt["draft_m"] / t_exact, rel=1e-9)
    assert abs(c["kg_fluid_m"] - nt["kg_corrected_m"]) < 1e-4
    # GM: KB + BM − KG_fluid, by hand at the exact draught.
    gm = t_exact / 2 + ref.B**2 / (12 * t_exact) - c["kg_fluid_m"]
    assert page["gm_m"] == pytest.approx(gm, abs=1e-10)
    assert abs(page["gm_m"] - nt["gm_m"]) < 5e-4


def test_gz_against_the_sections_and_navaltoolbox(both):
    page, nt = both
    heels = page["gz"]["heels_deg"]
    ours = page["gz"]["gz_m"]
    assert np.array_equal(heels, np.array(nt["heels_deg"]))
    theirs = np.array(nt["gz_free_trim_m"])
    exact = np.array([_gz_sections(h) for h in heels])
    # capsize is the exact section answer at every heel.
    assert np.max(np.abs(ours - exact)) < 1e-10
    # The liquid meets the tank's top and bottom at atan(1.5/4) = 20.56°,
    # the deck edge immerses at atan((D − T)/(B/2)) = 49.3°.
    clear = heels <= 20.0
    assert np.max(np.abs(ours[clear] - theirs[clear])) < 1e-12
    touching = (heels > 20.0) & (heels <= 45.0)
    assert np.max(np.abs(ours[touching] - theirs[touching])) < 2e-4
    # Beyond, navaltoolbox's own hull (no tank) departs from the section.
    assert abs(theirs[-1] - exact[-1]) > 1e-2
