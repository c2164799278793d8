"""The numba peer of benches/adaptive_lanes.rs (not part of CI).

The adaptive safe basin of the escape equation
x'' + 2 zeta x' + x - x^2 = F cos(Omega tau) (zeta = 0.05, F = 0.08,
Omega = 0.85, psi0 = 0): every cell centre of an N x N grid over
x in [-0.8, 1.1], x' in [-0.8, 0.8] (cell k: x index k // N, x' index k % N),
16 forcing cycles, capsize when x leaves (-1.5, 1.5), tested after every
accepted step.

The integrator is the scalar one of crates/roll/src/integrate (Stepper,
driven as in basin::adaptive_outcome): Dormand-Prince 5(4) with Hairer's
tableau, FSAL, the weighted RMS error norm with weights
atol + rtol max(|y_old|, |y_new|), Hairer's initial step (hinit), the PI
controller (SAFE 0.9, beta 0.04, alpha = 0.2 - 0.75 beta, ratio in
[0.2, 10], no growth after a rejection), a step stretched up to 1% to land
on each cycle end (where the time is set to the cycle end exactly), the
step after a landing not shrunk by it, a non-finite error shrinking the
step tenfold, a step-size underflow or a non-finite derivative counting as
capsize from the last state. Differences from ours, by design of a plain
numba code: the forcing is math.cos at each stage (ours rotates a carried
phase by a short series), the controller's powers are ** (ours: coarse
log2/exp2 to ~1e-4 of the factor). So trajectories agree to the tolerance,
not bitwise, and a few boundary cells may be classed differently.

rtol 1e-8, atol 1e-10. "one core": numba.set_num_threads(1) and a plain
loop; "prange": numba.prange over cells with the default threads.

Prints cells/s and the safe-cell count; --classes PATH writes the class
per cell (u8: 0 safe, 1 capsized to x > 0, 2 to x < 0) for an element-wise
comparison with the Rust bench (CAPSIZE_CLASSES=PATH cargo bench --bench
adaptive_lanes writes its own); --compare PATH reads that file and lists the
cells classed differently.

Run: /tmp/venv-numba/bin/python benches/adaptive_basin_numba.py [--n 201]
"""

import argparse
import math
import os
import time

import numba
import numpy as np

ZETA, F, OMEGA = 0.05, 0.08, 0.85
LO, HI = -1.5, 1.5
RTOL, ATOL = 1e-8, 1e-10
CYCLES = 16
MAX_STEPS = 1_000_000

C2, C3, C4, C5 = 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0
A21 = 1.0 / 5.0
A31, A32 = 3.0 / 40.0, 9.0 / 40.0
A41, A42, A43 = 44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0
A51, A52, A53, A54 = 19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0
A61, A62, A63, A64, A65 = (
    9017.0 / 3168.0,
    -355.0 / 33.0,
    46732.0 / 5247.0,
    49.0 / 176.0,
    -5103.0 / 18656.0,
)
A71, A73, A74, A75, A76 = 35.0 / 384.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0
E1, E3, E4, E5, E6, E7 = (
    71.0 / 57600.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
)
SAFE, BETA = 0.9, 0.04
EXPO1 = 0.2 - BETA * 0.75
FAC_MIN, FAC_MAX = 0.2, 10.0
D_LIN = 2.0 * ZETA


@numba.njit(inline="always")
def accel(t, x, v):
    # bias + F cos - D(v) - R(x), R by Horner on (0, 1, -1) as Polynomial::eval.
    r = (-1.0 * x + 1.0) * x + 0.0
    return 0.0 + F * math.cos(OMEGA * t) - v * (D_LIN + 0.0 * abs(v) + 0.0 * v * v) - r


@numba.njit(inline="always")
def initial_step(t, x, v, fx, fv):
    skx = ATOL + RTOL * abs(x)
    skv = ATOL + RTOL * abs(v)
    dnf = (fx / skx) ** 2 + (fv / skv) ** 2
    dny = (x / skx) ** 2 + (v / skv) ** 2
    if dnf <= 1e-10 or dny <= 1e-10:
        h = 1e-6
    else:
        h = math.sqrt(dny / dnf) * 0.01
    x1 = x + h * fx
    v1 = v + h * fv
    f1x = v1
    f1v = accel(t + h, x1, v1)
    der2 = math.sqrt(((f1x - fx) / skx) ** 2 + ((f1v - fv) / skv) ** 2) / h
    der12 = max(der2, math.sqrt(dnf))
    if der12 <= 1e-15:
        h1 = max(1e-6, h * 1e-3)
    else:
        h1 = (0.01 / der12) ** 0.2
    h = min(100.0 * h, h1)
    if math.isfinite(h) and h > 0.0:
        return h
    return 1e-6


@numba.njit
def outcome(x, v):
    """(class, cycle) of one cell: 0 safe, 1 capsized to x > 0, 2 to x < 0."""
    if not (LO < x < HI):
        return (2 if x <= LO else 1), 1
    period = 2.0 * math.pi / OMEGA
    t = 0.0
    fx = v
    fv = accel(t, x, v)
    h = 0.0
    facold = 1e-4
    for c in range(CYCLES):
        t_limit = (c + 1) * period
        reached = False
        while not reached:
            # One step_toward(t_limit).
            if h == 0.0:
                h = initial_step(t, x, v, fx, fv)
            last_rejected = False
            attempts = 0
            while True:
                attempts += 1
                if attempts > MAX_STEPS:
                    return 3, c + 1
                hs = h
                span = t_limit - t
                last = hs * 1.01 >= span
                if last:
                    hs = span
                if hs < 1e-14 * max(abs(t), 1.0):
                    return (2 if x <= LO else 1), c + 1
                k1x, k1v = fx, fv
                xs = x + hs * A21 * k1x
                vs = v + hs * A21 * k1v
                k2x, k2v = vs, accel(t + C2 * hs, xs, vs)
                xs = x + hs * A31 * k1x + hs * A32 * k2x
                vs = v + hs * A31 * k1v + hs * A32 * k2v
                k3x, k3v = vs, accel(t + C3 * hs, xs, vs)
                xs = x + hs * A41 * k1x + hs * A42 * k2x + hs * A43 * k3x
                vs = v + hs * A41 * k1v + hs * A42 * k2v + hs * A43 * k3v
                k4x, k4v = vs, accel(t + C4 * hs, xs, vs)
                xs = x + hs * A51 * k1x + hs * A52 * k2x + hs * A53 * k3x + hs * A54 * k4x
                vs = v + hs * A51 * k1v + hs * A52 * k2v + hs * A53 * k3v + hs * A54 * k4v
                k5x, k5v = vs, accel(t + C5 * hs, xs, vs)
                xs = x + hs * A61 * k1x + hs * A62 * k2x + hs * A63 * k3x + hs * A64 * k4x + hs * A65 * k5x
                vs = v + hs * A61 * k1v + hs * A62 * k2v + hs * A63 * k3v + hs * A64 * k4v + hs * A65 * k5v
                k6x, k6v = vs, accel(t + hs, xs, vs)
                xn = x + hs * A71 * k1x + hs * A73 * k3x + hs * A74 * k4x + hs * A75 * k5x + hs * A76 * k6x
                vn = v + hs * A71 * k1v + hs * A73 * k3v + hs * A74 * k4v + hs * A75 * k5v + hs * A76 * k6v
                k7x, k7v = vn, accel(t + hs, xn, vn)
                ex = (hs * E1) * k1x + (hs * E3) * k3x + (hs * E4) * k4x + (hs * E5) * k5x + (hs * E6) * k6x + (hs * E7) * k7x
                ev = (hs * E1) * k1v + (hs * E3) * k3v + (hs * E4) * k4v + (hs * E5) * k5v + (hs * E6) * k6v + (hs * E7) * k7v
                skx = ATOL + RTOL * max(abs(x), abs(xn))
                skv = ATOL + RTOL * max(abs(v), abs(vn))
                err2 = ((ex * ex) / (skx * skx) + (ev * ev) / (skv * skv)) / 2.0
                if not math.isfinite(err2):
                    h = hs * 0.1
                    last_rejected = True
                    continue
                err = math.sqrt(err2)
                if err2 <= 1.0:
                    ratio = SAFE * err ** (-EXPO1) * facold**BETA
                    ratio = min(max(ratio, FAC_MIN), FAC_MAX)
                    h_new = hs * ratio
                    if last_rejected:
                        h_new = min(h_new, hs)
                    facold = max(err, 1e-4)
                    if not (math.isfinite(k7x) and math.isfinite(k7v)):
                        return (2 if x <= LO else 1), c + 1
                    t = t_limit if last else t + hs
                    x, v = xn, vn
                    fx, fv = k7x, k7v
                    h = max(h_new, h) if last else h_new
                    reached = last
                    break
                h = hs * max(SAFE * err ** (-EXPO1), FAC_MIN)
                last_rejected = True
            if not (LO < x < HI):
                return (2 if x <= LO else 1), c + 1
    return 0, 0


@numba.njit
def cell(k, n):
    i, j = k // n, k % n
    return -0.8 + 1.9 * (i + 0.5) / n, -0.8 + 1.6 * (j + 0.5) / n


@numba.njit
def basin_serial(n, out):
    for k in range(n * n):
        x, v = cell(k, n)
        out[k] = outcome(x, v)[0]


@numba.njit(parallel=True)
def basin_parallel(n, out):
    for k in numba.prange(n * n):
        x, v = cell(k, n)
        out[k] = outcome(x, v)[0]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, default=201)
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--classes", help="write the class per cell (u8) here")
    ap.add_argument("--compare", help="compare element-wise with the classes (u8) in this file")
    ap.add_argument("--no-prange", action="store_true")
    a = ap.parse_args()
    n = a.n
    out = np.zeros(n * n, dtype=np.uint8)
    basin_serial(3, np.zeros(9, dtype=np.uint8))
    basin_parallel(3, np.zeros(9, dtype=np.uint8))
    print(f"load {os.getloadavg()}")
    runs = [("one core", basin_serial, 1)]
    if not a.no_prange:
        runs.append(("prange", basin_parallel, numba.config.NUMBA_NUM_THREADS))
    for name, fn, threads in runs:
        numba.set_num_threads(threads)
        best = math.inf
        for _ in range(a.reps):
            t0 = time.perf_counter()
            fn(n, out)
            best = min(best, time.perf_counter() - t0)
        safe = int((out == 0).sum())
        print(
            f"numba {name} ({threads} threads): {n}x{n}x{CYCLES} in {best:.3f} s, "
            f"{n * n / best:.0f} cells/s, safe {safe}, capsized+ {int((out == 1).sum())}, "
            f"capsized- {int((out == 2).sum())}; load {os.getloadavg()}"
        )
    if a.classes:
        out.tofile(a.classes)
    if a.compare:
        ours = np.fromfile(a.compare, dtype=np.uint8)
        if ours.size != out.size:
            raise SystemExit(f"{a.compare}: {ours.size} cells, expected {out.size}")
        diff = np.flatnonzero(ours != out)
        print(f"classes differing from {a.compare}: {diff.size} of {out.size} (ours safe {int((ours == 0).sum())})")
        for k in diff[:20]:
            x, v = cell(k, n)
            print(f"  cell {k} (x {x:+.5f}, xdot {v:+.5f}): numba {out[k]}, ours {ours[k]}")


if __name__ == "__main__":
    main()
