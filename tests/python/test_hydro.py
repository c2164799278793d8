"""Hull hydrostatics from Python: closed forms, numpy arrays, errors, and
agreement with the CLI."""

import json
import math
import os
import subprocess

import numpy as np
import pytest

import capsize
from cli_fixtures import require_cli


def test_box_hydrostatics_match_closed_forms():
    h = capsize.Hull.box(20.0, 8.0, 6.0)
    d = h.hydrostatics(draft=3.0, kg=4.0)
    assert d["volume_m3"] == pytest.approx(480.0, rel=1e-12)
    assert d["cob_m"][2] == pytest.approx(1.5, rel=1e-12)
    assert d["waterplane_area_m2"] == pytest.approx(160.0, rel=1e-12)
    assert d["bmt_m"] == pytest.approx(64.0 / 36.0, rel=1e-12)
    assert d["gmt_m"] == pytest.approx(1.5 + 64.0 / 36.0 - 4.0, rel=1e-12)
    assert isinstance(h.centroid, np.ndarray) and h.centroid.shape == (3,)


def test_gz_curve_returns_numpy_arrays_and_obeys_the_wall_sided_formula():
    h = capsize.Hull.box(40.0, 10.0, 8.0)
    heels = np.arange(0.0, 36.0, 5.0)
    c = h.gz_curve(heels, kg=3.5, volume=40 * 10 * 4.0)
    assert isinstance(c.gz_m, np.ndarray) and c.gz_m.shape == heels.shape
    bm, gm = 100 / 48, 2.0 + 100 / 48 - 3.5
    phi = np.radians(heels)
    exact = np.sin(phi) * (gm + 0.5 * bm * np.tan(phi) ** 2)
    np.testing.assert_allclose(c.gz_m, exact, atol=1e-10)
    assert c.balanced.dtype == np.bool_
    assert set(c.summary) >= {"gz_max_m", "angle_vanishing_deg", "area_0_30_mrad"}


def test_equilibrium_and_kn():
    h = capsize.Hull.box(40.0, 10.0, 10.0)
    e = h.equilibrium(volume=1600.0, kg=4.0, tcg=0.3)
    assert e["stable"] and e["heel_deg"] > 0
    kn = h.kn([1600.0, 2000.0], [0.0, 30.0, 60.0])
    assert kn.shape == (2, 3) and kn[0, 0] == pytest.approx(0.0, abs=1e-12)


def test_bad_input_raises_value_error_with_the_rust_message():
    with pytest.raises(ValueError, match="invalid parameter B"):
        capsize.Hull.box(1.0, -1.0, 1.0)
    with pytest.raises(ValueError, match="open mesh: 3 boundary edges"):
        capsize.Hull.from_arrays(np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1.0]]), np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2]]))
    with pytest.raises(OSError):
        capsize.Hull.from_file("/nonexistent.stl")
    h = capsize.Hull.box(10.0, 4.0, 3.0)
    with pytest.raises(ValueError, match="entirely out of the water"):
        h.hydrostatics(draft=-1.0)
    with pytest.raises(ValueError, match="outside"):
        h.gz_curve([0.0, 10.0], kg=1.0, volume=1e6)
    with pytest.raises(ValueError):
        h.gz_curve([0.0, 10.0], kg=1.0)


def capsize_cli():
    exe = require_cli()
    return exe


def test_cli_and_python_give_identical_numbers():
    exe = capsize_cli()
    spec = "wigley:L=100,B=10,T=6.25,D=10,nx=40,nz_below=8"
    out = subprocess.run([exe, "gz", spec, "--volume", "3000", "--kg", "4", "--heels", "0:60:10", "--json"], check=True, capture_output=True, text=True)
    cli = json.loads(out.stdout)
    c = capsize.Hull.from_spec(spec).gz_curve(np.arange(0.0, 61.0, 10.0), kg=4.0, volume=3000.0)
    assert [p["gz_m"] for p in cli["points"]] == list(c.gz_m)
    out = subprocess.run([exe, "hydrostatics", spec, "--draft", "5", "--json"], check=True, capture_output=True, text=True)
    assert json.loads(out.stdout)["volume_m3"] == capsize.Hull.from_spec(spec).hydrostatics(draft=5.0)["volume_m3"]


def test_cli_bad_input_prints_one_line_and_exits_non_zero():
    exe = capsize_cli()
    r = subprocess.run([exe, "hydrostatics", "box:L=1,B=1", "--draft", "1"], capture_output=True, text=True)
    assert r.returncode != 0
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("capsize: error:") and "missing D" in lines[0]


def test_free_trim_curves_balance_and_mark_gaps():
    h = capsize.Hull.pontoon(20.0, 14.0, 6.0, 6.0, nx=6, ny=4, nz=4)
    heels = np.arange(0.0, 31.0, 5.0)
    c = h.gz_free_trim(heels, kg=3.5, volume=0.45 * h.volume, lcg=-0.9, axis="z")
    assert c.balanced.all() and np.all(np.abs(c.le_m) < 1e-9)
    # By default both start from the upright (balanced) trim; compared at a
    # common initial trim of 0, balancing lowers the potential energy: BZ
    # never exceeds the fixed-trim one. That trim is not a balance, so heel 0
    # does not balance about z' (no spurious 90° twist).
    z0 = h.gz_free_trim(heels, kg=3.5, volume=0.45 * h.volume, lcg=-0.9, axis="z", initial_trim=0.0)
    fixed = h.gz_free_trim(heels, kg=3.5, volume=0.45 * h.volume, lcg=-0.9, axis="fixed", initial_trim=0.0)
    assert not z0.balanced[0] and z0.balanced[1:].all()
    assert np.all(z0.bz_m[1:] <= fixed.bz_m[1:] + 1e-12)
    assert abs(c.gz_m[0]) < 1e-12
    with pytest.raises(ValueError, match="axis"):
        h.gz_free_trim(heels, kg=3.5, volume=100.0, axis="w")


def test_imo_criteria_on_a_closed_form_curve():
    heels = np.arange(0.0, 91.0)
    gz = 0.5 * np.sin(2 * np.radians(heels))
    c = capsize.imo_criteria(heels, gz, 1.0)
    assert len(c) == 6 and all(k["pass"] for k in c)
    assert c[0]["actual"] == pytest.approx(0.25 * (1 - np.cos(np.radians(60))), rel=1e-5)
    with pytest.raises(ValueError):
        capsize.imo_criteria(heels, gz[:5], 1.0)


def test_lost_buoyancy_from_python():
    hull = capsize.Hull.box(40.0, 10.0, 10.0)
    comp = capsize.Hull.from_spec("box:L=10,B=10,D=10")
    # The compartment sits at midships: losing it all leaves 3000 m³.
    damaged = hull.with_lost_buoyancy([(comp, 1.0)])
    assert damaged.volume == pytest.approx(3000.0, rel=1e-12)
    d = damaged.hydrostatics(draft=4.0)
    assert d["waterplane_area_m2"] == pytest.approx(300.0, rel=1e-12)
    with pytest.raises(ValueError, match="permeability"):
        hull.with_lost_buoyancy([(comp, 2.0)])


def test_azimuth_scan_finds_the_minimum_stability_root():
    h = capsize.Hull.pontoon(20.0, 14.0, 6.0, 6.0, nx=6, ny=4, nz=4)
    s = h.azimuth_scan(15.0, kg=3.5, volume=0.45 * h.volume, lcg=-0.9, steps=144)
    assert isinstance(s["le_m"], np.ndarray) and s["le_m"].shape == s["trim_deg"].shape
    best = [r for r in s["roots"] if r["minimum_stability"]]
    assert len(best) == 1 and best[0]["kind"] == "minimum"
    # It is the smallest dynamic arm among the roots.
    assert best[0]["ld_mrad"] == min(r["ld_mrad"] for r in s["roots"])


def test_from_arrays_takes_any_numeric_dtype_and_plain_lists():
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1.0]])
    t = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    want = 1.0 / 6.0
    for vv, tt in [
        (v, t),
        (v.astype(np.float32), t.astype(np.int32)),
        (v.astype(np.int64), t.astype(np.uint16)),
        (v.tolist(), t.tolist()),
        (v, t.astype(np.float64)),
        (np.asfortranarray(v), t[:, :]),
    ]:
        assert capsize.Hull.from_arrays(vv, tt).volume == pytest.approx(want, rel=1e-12)
    with pytest.raises(ValueError, match="N×3"):
        capsize.Hull.from_arrays(v[:, :2], t)
    with pytest.raises(ValueError, match="N×3"):
        capsize.Hull.from_arrays([], t)
    with pytest.raises(ValueError, match="numbers"):
        capsize.Hull.from_arrays(np.array([["a", "b", "c"]]), t)
    with pytest.raises(ValueError, match="not a vertex index"):
        capsize.Hull.from_arrays(v, t + 0.5)
    with pytest.raises(ValueError, match="not a vertex index"):
        capsize.Hull.from_arrays(v, -t)


def test_signatures_show_the_real_defaults():
    # rho comes from capsize::spec (HullSpec's Default), which pyo3's
    # signature shows as `...`; the stubs give the real value in their
    # "Defaults (...)" line (test_frontends_loci.py holds every one to the spec).
    from stubs import STUBS, stub_defaults

    rho = capsize._capsize._spec_defaults()["hull"]["rho"]
    assert rho == 1.025
    for f in [capsize.Hull.hydrostatics, capsize.Hull.equilibrium, capsize.Hull.gz_curve, capsize.Hull.gz_free_trim, capsize.Hull.azimuth_scan, capsize.Hull.roll_table, capsize.Hull.criteria]:
        sig = f.__text_signature__
        assert "rho=..." in sig and "Ellipsis" not in sig, sig
        assert stub_defaults(STUBS, f"Hull.{f.__name__}")["rho"] == rho, f.__name__
    assert 'units="m"' in capsize.Hull.from_file.__text_signature__ or "units='m'" in capsize.Hull.from_file.__text_signature__


def test_single_heels_and_one_point_criteria_never_raise_panic_exception():
    h = capsize.Hull.box(10.0, 4.0, 3.0)
    for heels in ([5.0], [10.0], np.array([0.0])):
        assert len(h.gz_curve(heels, kg=1.0, volume=60.0)) == 1
        assert len(h.gz_free_trim(heels, kg=1.0, volume=60.0)) == 1
        assert len(h.gz_free_trim(heels, kg=1.0, volume=60.0, solver="krylov")) == 1
        assert h.kn([60.0], heels).shape == (1, 1)
    with pytest.raises(ValueError, match="at least two points"):
        capsize.imo_criteria([0.0], [0.0], 1.0)
    with pytest.raises(ValueError):
        capsize.imo_criteria([], [], 1.0)
    with pytest.raises(ValueError, match="flooding"):
        capsize.imo_criteria([0.0, 10.0, 20.0], [0.0, 0.1, 0.2], 1.0, 200.0)
    for bad in ([], [float("nan")], [0.0, float("inf")]):
        with pytest.raises(ValueError):
            h.gz_curve(bad, kg=1.0, volume=60.0)
    with pytest.raises(ValueError):
        h.kn([], [0.0, 10.0])


def test_the_triangle_budget_refuses_huge_specs_at_once():
    with pytest.raises(ValueError, match="CAPSIZE_MAX_TRIANGLES"):
        capsize.Hull.from_spec("box:L=10,B=10,D=10,nx=100000,ny=100000,nz=100000")
    with pytest.raises(ValueError, match="triangles"):
        capsize.Hull.box(10.0, 10.0, 10.0, nx=100000, ny=100000, nz=100000)


def write_binary_stl(path, triangles):
    import struct
    with open(path, "wb") as f:
        f.write(b"\0" * 80 + struct.pack("<I", len(triangles)))
        for tri in triangles:
            f.write(struct.pack("<3f", 0, 0, 0))
            for p in tri:
                f.write(struct.pack("<3f", *p))
            f.write(b"\0\0")


def test_from_file_scales_mirrors_and_closes_a_cad_half_hull(tmp_path):
    # The port half of a 120 x 20 x 12 m box in millimetres, open on the
    # centreplane and at the deck.
    x0, x1, y1, z1 = -60000.0, 60000.0, 10000.0, 12000.0
    quads = [
        ((x0, 0, 0), (x0, y1, 0), (x1, y1, 0), (x1, 0, 0)),
        ((x0, y1, 0), (x0, y1, z1), (x1, y1, z1), (x1, y1, 0)),
        ((x0, 0, 0), (x0, 0, z1), (x0, y1, z1), (x0, y1, 0)),
        ((x1, 0, 0), (x1, y1, 0), (x1, y1, z1), (x1, 0, z1)),
    ]
    tris = [t for a, b, c, d in quads for t in ((a, b, c), (a, c, d))]
    p = tmp_path / "half.stl"
    write_binary_stl(p, tris)
    with pytest.raises(ValueError, match="--mirror"):
        capsize.Hull.from_file(p)
    h = capsize.Hull.from_file(p, units="mm", mirror=True, close_deck=True)
    assert h.volume == pytest.approx(120 * 20 * 12, rel=1e-12)
    assert len(h.notes) == 3 and "mirrored" in h.notes[1] and "z = 12.0000" in h.notes[2]
    assert h.warnings == []
    big = capsize.Hull.from_file(p, mirror=True, close_deck=True)
    assert any("implausible" in w for w in big.warnings)
    assert capsize.Hull.from_file(p, scale=0.002, mirror=True, close_deck=True).volume == pytest.approx(8 * 120 * 20 * 12, rel=1e-12)
    with pytest.raises(ValueError, match="units"):
        capsize.Hull.from_file(p, units="yd")
    with pytest.raises(ValueError, match="weld tolerance"):
        capsize.Hull.from_file(p, weld_tol=-1.0)


def test_garbage_files_and_unknown_specs_have_clear_messages(tmp_path):
    p = tmp_path / "noise.stl"
    p.write_bytes(bytes((i * 37 + 11) % 256 for i in range(1000)))
    with pytest.raises(ValueError, match="not an STL file"):
        capsize.Hull.from_file(p)
    with pytest.raises(ValueError, match="built-in specs are box:L="):
        capsize.Hull.from_spec("sphere:R=3")
    with pytest.raises(OSError, match="directory"):
        capsize.Hull.from_file(tmp_path)


def test_criteria_take_gm0_upright_and_report_the_loll():
    # Box B = 20, T = 10, KG 8.6: GM0 = 5 + 10/3 - 8.6 < 0, loll at tan φ = 0.4.
    h = capsize.Hull.box(40.0, 20.0, 20.0, nx=2, ny=2, nz=2)
    r = h.criteria(kg=8.6, volume=8000.0)
    assert r["gm0_m"] == pytest.approx(5 + 10 / 3 - 8.6, abs=1e-9)
    assert r["angle_of_loll_deg"] == pytest.approx(math.degrees(math.atan(0.4)), abs=1e-6)
    assert not r["pass"]
    assert h.upright(kg=8.6, volume=8000.0)["gmt_m"] == pytest.approx(r["gm0_m"], abs=1e-12)
    e = h.equilibrium(kg=8.6, volume=8000.0)
    assert e["condition"] == "loll" and len(e["alternatives"]) == 1 and "lolls" in e["note"]
    inv = capsize.Hull.box(40.0, 10.0, 10.0).equilibrium(kg=9.0, volume=1600.0)
    assert inv["condition"] == "inverted" and inv["heel_deg"] == 180.0 and inv["draft_m"] == pytest.approx(6.0)
