"""Pickling of the Python objects (through their serde state): every round
trip gives an object whose results are the same bits as the original's."""

import pickle

import numpy as np
import pytest

import capsize
from capsize import roll


def _same(a, b):
    """Bitwise equality of floats, arrays, dicts and lists (NaN equal to NaN)."""
    if isinstance(a, dict):
        assert a.keys() == b.keys()
        for k in a:
            _same(a[k], b[k])
    elif isinstance(a, (list, tuple)):
        assert len(a) == len(b)
        for x, y in zip(a, b):
            _same(x, y)
    elif isinstance(a, np.ndarray):
        assert a.dtype == b.dtype and a.shape == b.shape
        assert a.tobytes() == b.tobytes()
    elif isinstance(a, float):
        assert np.float64(a).tobytes() == np.float64(b).tobytes()
    else:
        assert a == b


def _roundtrip(obj):
    data = pickle.dumps(obj)
    back = pickle.loads(data)
    assert type(back) is type(obj)
    return back


HULL_MODEL = None


def _hull_model():
    global HULL_MODEL
    if HULL_MODEL is None:
        h = capsize.Hull.box(10.0, 10.0, 10.0)
        HULL_MODEL = roll.Model.from_hull(h, kg=3.0, volume=500.0, zeta=0.04, forcing=0.05, omega=0.9)
    return HULL_MODEL


@pytest.mark.parametrize(
    "make",
    [
        lambda: roll.Model.escape(zeta=0.07, forcing=0.061, omega=0.83, psi0_deg=12.5, bias=0.01, d2=0.02),
        lambda: roll.Model.cubic(forcing=0.2, omega=1.1, d3=0.03),
        lambda: roll.Model.seventh_order(1.3, 0.9, forcing=0.1),
        lambda: roll.Model([0.0, 1.0, 0.1, -1.1 / 3.0], zeta=0.02),
        lambda: roll.Model.from_gz([0, 10, 20, 30, 40, 50, 60], [0, 0.17, 0.3, 0.33, 0.25, 0.1, -0.08], 1.0,
                                   forcing=0.05),
        _hull_model,
    ],
)
def test_model_round_trip_is_bitwise(make):
    m = make()
    b = _roundtrip(m)
    assert repr(b) == repr(m)
    for name in ["zeta", "forcing", "omega", "psi0_deg", "bias", "period"]:
        _same(getattr(m, name), getattr(b, name))
    xs = np.linspace(-1.4, 1.4, 57)
    _same([m.restoring(float(x)) for x in xs], [b.restoring(float(x)) for x in xs])
    _same([m.rhs(0.3, float(x), 0.2) for x in xs], [b.rhs(0.3, float(x), 0.2) for x in xs])
    sa = m.simulate(y0=(0.1, 0.0), periods=3.0)
    sb = b.simulate(y0=(0.1, 0.0), periods=3.0)
    _same(sa, sb)
    # Pickling twice gives the same bytes: the state is canonical.
    assert pickle.dumps(b) == pickle.dumps(m)


def test_hull_round_trip_is_bitwise():
    intact = capsize.Hull.wigley(100.0, 10.0, 6.25, 8.0, nx=30, nz_below=8)
    comp = capsize.Hull.box(10.0, 4.0, 3.0)
    damaged = capsize.Hull.pontoon(40.0, 12.0, 12.0, 8.0).with_lost_buoyancy([(comp, 0.85)])
    for h in [intact, damaged]:
        b = _roundtrip(h)
        assert b.triangle_count == h.triangle_count
        _same(b.volume, h.volume)
        _same(b.centroid, h.centroid)
        _same(b.bounds, h.bounds)
        _same(b.hydrostatics(4.0, heel=7.0, trim=0.5, kg=4.0), h.hydrostatics(4.0, heel=7.0, trim=0.5, kg=4.0))
        ga = h.gz_curve([0, 15, 30, 45], kg=4.0, volume=0.4 * h.volume)
        gb = b.gz_curve([0, 15, 30, 45], kg=4.0, volume=0.4 * h.volume)
        _same(ga.gz_m, gb.gz_m)
        _same(ga.summary, gb.summary)
    # The damaged hull keeps its compartment: less volume than the intact pontoon.
    assert _roundtrip(damaged).volume < capsize.Hull.pontoon(40.0, 12.0, 12.0, 8.0).volume


def test_gz_curves_round_trip_is_bitwise():
    h = capsize.Hull.box(20.0, 8.0, 6.0, nx=6, ny=4, nz=4)
    load = dict(kg=2.5, volume=0.45 * h.volume)
    heels = [0.0, 5.0, 10.0, 20.0, 30.0, 40.0, 60.0]
    for curve in [h.gz_curve(heels, **load), h.gz_free_trim(heels, axis="z", **load)]:
        b = _roundtrip(curve)
        assert len(b) == len(curve)
        for name in ["heel_deg", "gz_m", "trim_deg", "le_m", "ld_mrad", "bz_m", "balanced", "summary"]:
            _same(getattr(curve, name), getattr(b, name))


def test_basin_round_trip_is_bitwise():
    m = roll.Model.escape(forcing=0.07, omega=0.85)
    for ref in [True, False]:
        a = roll.basin(m, nx=25, nv=21, cycles=6, attractor_cycles=40, reference=ref)
        b = _roundtrip(a)
        for name in ["classes", "capsize_cycle", "on_main_attractor", "x", "xdot", "safe_fraction",
                     "lim", "attractor", "bounds", "cycles"]:
            _same(getattr(a, name), getattr(b, name))
        if ref:
            _same(a.gim, b.gim)
            _same(a.lim_normalized, b.lim_normalized)
        else:
            assert b.gim is None and b.lim_normalized is None
        assert repr(a) == repr(b)


def test_bad_states_raise_value_error():
    with pytest.raises(ValueError, match="unpickle"):
        roll.Model._from_state(b"{not json")
    with pytest.raises(ValueError):
        # A model state with an invalid (negative) frequency ratio.
        good = pickle.dumps(roll.Model.escape())
        state = roll.Model.escape().__reduce__()[1][0].replace(b'"omega":0.85', b'"omega":-1.0')
        assert state != good
        roll.Model._from_state(state)
    with pytest.raises(ValueError):
        capsize.Hull._from_state(b'{"vertices":[[0,0,0]],"triangles":[[0,1,2]],"lost":[]}')
    with pytest.raises(ValueError, match="grid"):
        st = roll.basin(roll.Model.escape(), nx=9, nv=9, cycles=2, attractor_cycles=10).__reduce__()[1][0]
        roll.Basin._from_state(st.replace(b'"nx":9', b'"nx":10'))
