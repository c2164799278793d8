"""capsize: hydrostatics of freely floating hulls and nonlinear capsize in beam seas.

Units are SI (m, m^3, t, s); angles are in degrees at every interface.
Ship axes: x forward, y to port, z up; heel to port is positive.
"""

from . import _capsize
from ._capsize import *  # noqa: F401,F403
from . import roll

__version__ = _capsize.__version__


def booklet(path):
    """The stability booklet of a ship description file (TOML), as
    ``capsize booklet`` computes it: a dict with one page per loading
    condition (``pages``), each with its loading, equilibrium, GZ curves,
    θf, deck immersion, IS Code 2.2 and 2.3 criteria and KN cross curves.

    The curves are numpy arrays: ``page["gz"]["heels_deg"]`` and
    ``page["gz"]["gz_m"]`` (NaN where the hull does not balance), the same
    for ``page["gz_conventional"]`` and, for a ship that lists or lolls,
    ``page["gz_starboard"]`` (the negative heels, computed), and
    ``page["kn"]["kn_m"]`` (one row per displacement). Each GZ curve has
    ``freeboard_m`` beside ``gz_m``: the least height of the deck edge above
    the heeled waterplane at each heel (negative once it is under water).

    Every condition has its page: one that fails says why in words in
    ``page["failures"]`` (GM ≤ 0 and the angle of loll, the deck edge under
    water and the freeboard, a criterion not met or not assessed), and one
    that could not be judged at all has only ``condition``, ``pass`` (False),
    ``failures`` and ``notes``. ``page["list_deg"]`` is the list or the angle
    of loll (positive to port). Raises ValueError on a bad file or loading
    (a tank overfilled, a loading heavier than the hull can float).
    """
    import numpy as np

    b = _capsize._booklet(str(path))

    def arr(v):
        return np.array([np.nan if x is None else x for x in v], dtype=float)

    for p in b["pages"]:
        if "kn" not in p:
            continue
        for key in ("gz", "gz_conventional", "gz_starboard"):
            if p.get(key) is not None:
                p[key]["heels_deg"] = arr(p[key]["heels_deg"])
                p[key]["gz_m"] = arr(p[key]["gz_m"])
                p[key]["freeboard_m"] = arr(p[key]["freeboard_m"])
        kn = p["kn"]
        kn["heels_deg"] = arr(kn["heels_deg"])
        kn["displacements_t"] = arr(kn["displacements_t"])
        kn["kn_m"] = np.array([arr(row) for row in kn["kn_m"]], dtype=float)
    return b


SGISC_MODES = (
    "dead_ship",
    "excessive_acceleration",
    "pure_loss",
    "parametric_roll",
    "surf_riding",
)


def sgisc(path, condition=None):
    """The second-generation intact stability criteria (MSC.1/Circ.1627)
    of a ship description file (TOML), as ``capsize sgisc`` computes them:
    a dict with one entry per loading condition (``conditions``, each with
    its ``page`` or the ``error`` that kept it from being assessed), the
    limiting KG curves (``limiting``) and every line on what could not be
    checked against the Circular's text (``unverified``).

    Beside the nested results, numpy arrays over (condition, mode, level),
    the modes in the order of ``capsize.SGISC_MODES`` and the levels 1, 2:
    ``index``, ``standard`` and ``margin`` (float, NaN where not assessed),
    ``passed`` and ``assessed`` (bool); and over (condition, mode)
    ``direct_index`` (the direct assessment's index: C_direct for dead ship,
    NaN where there is none). With ``condition`` only that loading
    condition is assessed (and no limiting curves are computed). Raises
    ValueError on a bad file or input (a scatter table whose cells do not
    sum to its stated total, a negative speed).
    """
    return _sgisc_arrays(_capsize._sgisc(str(path), condition))


def _sgisc_arrays(r):
    """``r`` (the nested result of ``_capsize._sgisc``) with ``capsize.sgisc``'s
    numpy arrays over (condition, mode, level) and per limiting curve."""
    import numpy as np

    n = len(r["conditions"])
    shape = (n, len(SGISC_MODES), 2)
    index = np.full(shape, np.nan)
    standard = np.full(shape, np.nan)
    margin = np.full(shape, np.nan)
    passed = np.zeros(shape, dtype=bool)
    assessed = np.zeros(shape, dtype=bool)
    direct = np.full(shape[:2], np.nan)
    for i, c in enumerate(r["conditions"]):
        page = c.get("page")
        if page is None:
            continue
        for m in page["modes"]:
            j = SGISC_MODES.index(m["mode"])
            if m.get("direct") is not None:
                direct[i, j] = m["direct"]["index"]
            for k, key in enumerate(("level1", "level2")):
                lv = m[key]
                standard[i, j, k] = lv["standard"]
                if lv["index"] is not None:
                    index[i, j, k] = lv["index"]
                if lv["margin"] is not None:
                    margin[i, j, k] = lv["margin"]
                passed[i, j, k] = lv["verdict"] == "pass"
                assessed[i, j, k] = lv["verdict"] != "not_assessed"
    r.update(index=index, standard=standard, margin=margin, passed=passed, assessed=assessed,
             direct_index=direct)
    lim = r.get("limiting")
    if lim is not None:
        for curve in lim["curves"]:
            curve["displacement_t"] = np.array([p["displacement_t"] for p in curve["points"]], dtype=float)
            curve["kg_max_m"] = np.array(
                [np.nan if p["kg_max_m"] is None else p["kg_max_m"] for p in curve["points"]], dtype=float
            )
    return r
