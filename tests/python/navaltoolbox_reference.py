"""Reference figures from navaltoolbox for the box-barge comparison (issue 13).

Not a pytest module (no ``test_`` prefix): run it by hand, in a venv with
``pip install navaltoolbox numpy`` (0.9.3 when written), e.g.

    python tests/python/navaltoolbox_reference.py [box.stl]

The case: a box barge L = 100, B = 10, D = 8 m with its origin at the aft end
on the keel and centreline (x in [0, 100], y in [-5, 5], z in [0, 8]);
lightship 2000 t at (50, 0, 4.0); one box tank x in [40, 60], y in [-4, 4],
z in [0.5, 3.5], filled 50 % by volume with fluid of 1.0 t/m³; sea water
1.025 t/m³.

navaltoolbox's conventions, as found by probing 0.9.3 (see the report):

* SI with masses in kg and densities in kg/m³ (converted to t here);
* axes x forward, y to port, z up; the origin is the STL's own;
* heel positive = starboard down (the opposite of capsize's port-down), so
  for a loading symmetric about the centreline GZ(φ) is the same odd
  function in both; trim positive = bow down;
* the tank's free-surface moment ``free_surface_moment_t`` is i_t in m⁴
  (multiply by the fluid density in t/m³ for t·m);
* GZ curves are computed with free trim unless ``fixed_trim`` is given; the
  fluid in the tanks is moved with the heel (its centroid is recomputed in
  the inclined tank, so G moves), and no FSM correction enters GZ;
  GM (``gmt``) is corrected by ΣFSM/Δ, ``gmt_dry`` is not;
* the hydrostatics' draught solver (``from_loading``) stops at a tolerance
  (draught to about 2e-4 m here); the GZ curve's own draught is exact.
"""

from __future__ import annotations

import math
import struct
import sys
import tempfile
from pathlib import Path

L, B, D = 100.0, 10.0, 8.0
LIGHTSHIP_T, KG_LIGHT, LCG_LIGHT = 2000.0, 4.0, 50.0
TANK = (40.0, 60.0, -4.0, 4.0, 0.5, 3.5)
FILL_PERCENT = 50.0
RHO_FLUID = 1.0  # t/m³
RHO_SEA = 1.025  # t/m³
HEELS = [float(h) for h in range(0, 61, 5)]


def write_box_stl(path: str | Path, l: float = L, b: float = B, d: float = D) -> Path:
    """A binary STL of the box x in [0, l], y in [-b/2, b/2], z in [0, d],
    twelve triangles with outward normals."""
    xs, ys, zs = (0.0, l), (-b / 2, b / 2), (0.0, d)

    def v(i: int, j: int, k: int) -> tuple[float, float, float]:
        return (xs[i], ys[j], zs[k])

    quads = [  # corners counter-clockwise seen from outside, and the normal
        (v(0, 0, 0), v(0, 1, 0), v(1, 1, 0), v(1, 0, 0), (0, 0, -1)),
        (v(0, 0, 1), v(1, 0, 1), v(1, 1, 1), v(0, 1, 1), (0, 0, 1)),
        (v(0, 0, 0), v(1, 0, 0), v(1, 0, 1), v(0, 0, 1), (0, -1, 0)),
        (v(0, 1, 0), v(0, 1, 1), v(1, 1, 1), v(1, 1, 0), (0, 1, 0)),
        (v(0, 0, 0), v(0, 0, 1), v(0, 1, 1), v(0, 1, 0), (-1, 0, 0)),
        (v(1, 0, 0), v(1, 1, 0), v(1, 1, 1), v(1, 0, 1), (1, 0, 0)),
    ]
    path = Path(path)
    with open(path, "wb") as f:
        f.write(b"capsize box barge".ljust(80, b" "))
        f.write(struct.pack("<I", 2 * len(quads)))
        for a, b_, c, d_, n in quads:
            for tri in ((a, b_, c), (a, c, d_)):
                f.write(struct.pack("<3f", *n))
                for p in tri:
                    f.write(struct.pack("<3f", *p))
                f.write(struct.pack("<H", 0))
    return path


def reference(stl_path: str | Path) -> dict:
    """navaltoolbox's figures for the case above, in t, m, t·m and degrees."""
    import navaltoolbox as ntb

    rho_sea = RHO_SEA * 1000.0
    vessel = ntb.Vessel(ntb.Hull(str(stl_path)))
    tank = ntb.Tank.from_box("T1", *TANK, RHO_FLUID * 1000.0)
    tank.fill_percent = FILL_PERCENT
    vessel.add_tank(tank)

    lc = ntb.LoadingCondition("box barge, tank 50 %")
    lc.add_mass_simple(
        "Lightship",
        LIGHTSHIP_T * 1000.0,
        (LCG_LIGHT, 0.0, KG_LIGHT),
        ntb.MassCategory.lightship(),
    )
    lc.set_tank_fill_percent("T1", FILL_PERCENT)
    lc.apply(vessel)
    mass_kg, cog = lc.resolve(vessel)

    fsm_tm = tank.free_surface_moment_t * RHO_FLUID  # m⁴ · t/m³
    hs = ntb.HydrostaticsCalculator(vessel, rho_sea).from_loading(lc)
    calc = ntb.StabilityCalculator(vessel, rho_sea)
    free = calc.gz_curve_from_loading(lc, HEELS)
    fixed = calc.gz_curve_from_loading(lc, HEELS, fixed_trim=0.0)
    points = free.get_stability_points()
    return {
        "navaltoolbox_version": _version(),
        "tank_volume_m3": tank.total_volume,
        "tank_fill_volume_m3": tank.fill_volume,
        "tank_fluid_mass_t": tank.fluid_mass / 1000.0,
        "tank_fluid_centre_m": tuple(tank.center_of_gravity),
        "tank_fsm_tm": fsm_tm,
        "tank_fsm_l_tm": tank.free_surface_moment_l * RHO_FLUID,
        "displacement_t": mass_kg / 1000.0,
        "cog_solid_m": tuple(cog),
        "kg_solid_m": cog[2],
        "fsc_m": hs.free_surface_correction_t,
        "kg_corrected_m": cog[2] + hs.free_surface_correction_t,
        "draft_m": hs.draft,
        "kb_m": hs.vcb,
        "bmt_m": hs.bmt,
        "gm_m": hs.gmt,
        "gm_solid_m": hs.gmt_dry,
        "heels_deg": list(free.heels()),
        "gz_free_trim_m": list(free.values()),
        "gz_fixed_trim_m": list(fixed.values()),
        "trim_deg": [p.trim for p in points],
        "gz_draft_m": [p.draft for p in points],
        # G with the fluid moved at each heel (ship axes).
        "cog_at_heel_m": [tuple(p.cog) for p in points],
    }


def _version() -> str:
    try:
        from importlib.metadata import version

        return version("navaltoolbox")
    except Exception:  # pragma: no cover - only informative
        return "unknown"


def hand() -> dict:
    """The same quantities by hand (wall-sided box, exact FSM), to read the
    differences against."""
    fill = FILL_PERCENT / 100.0
    x0, x1, y0, y1, z0, z1 = TANK
    lt, bt, ht = x1 - x0, y1 - y0, z1 - z0
    vf = lt * bt * ht * fill
    mf = RHO_FLUID * vf
    zf = z0 + 0.5 * ht * fill
    fsm = RHO_FLUID * lt * bt**3 / 12.0
    disp = LIGHTSHIP_T + mf
    kg = (LIGHTSHIP_T * KG_LIGHT + mf * zf) / disp
    t = disp / RHO_SEA / (L * B)
    kb, bm = t / 2.0, B**2 / (12.0 * t)
    fsc = fsm / disp
    return {
        "tank_fluid_mass_t": mf,
        "tank_fluid_centre_m": (0.5 * (x0 + x1), 0.5 * (y0 + y1), zf),
        "tank_fsm_tm": fsm,
        "displacement_t": disp,
        "kg_solid_m": kg,
        "kg_corrected_m": kg + fsc,
        "draft_m": t,
        "gm_m": kb + bm - kg - fsc,
        "gm_solid_m": kb + bm - kg,
        # Wall-sided GZ with the corrected KG (valid while the deck edge is
        # dry and the bilge wet: tan φ < min((D − T), T)/(B/2)).
        "gz_wall_sided_corrected_m": [
            math.sin(math.radians(h))
            * (kb + bm - kg - fsc + 0.5 * bm * math.tan(math.radians(h)) ** 2)
            for h in HEELS
        ],
    }


if __name__ == "__main__":
    if len(sys.argv) > 1:
        stl = Path(sys.argv[1])
    else:
        stl = write_box_stl(Path(tempfile.mkdtemp()) / "box.stl")
    ref, by_hand = reference(stl), hand()
    for k, v in ref.items():
        print(f"{k:24} {v}")
    print("-- by hand --")
    for k, v in by_hand.items():
        print(f"{k:24} {v}")
