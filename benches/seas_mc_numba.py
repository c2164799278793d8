"""The numba peer of benches/seas_mc.rs (not part of CI).

The same brute-force Monte Carlo, timed the same way, for both cases of the
Rust bench:
- "escape": x'' + 0.1 x' + x - x^2 = F(tau) (zeta = 0.05) in a JONSWAP sea
  (Hs = 1.5 m, Tp = 10 s, gamma = 3.3; phi_v = 0.8 rad, r = 1,
  omega0 = 2 pi / 10 s), capsize bounds (-1e6, 1.5);
- "ship120": the trial ship's GZ curve (0..90 deg in 5 deg steps, the Rust
  bench's table) as the same C2 not-a-knot cubic spline in Hermite power
  form over x = phi/phi_v, read by index on its even nodes and extended
  linearly beyond them; omega0 = sqrt(g GM / (1.15 k_xx^2)), k_xx = 8 m;
  JONSWAP Hs = 2 m, Tp = 12 s; bounds (-1.5, 1.5).
Both: 200 components (frequencies jittered in equal bins over the band
where the sea spectrum is at least 1% of its peak, amplitudes
sqrt(2 S_F dOmega), uniform phases), classical RK4 with 40 steps per
natural period, D(v) = v (c1 + c2 |v| + c3 v^2), from rest, 20 periods of
transient then 500 of exposure, 64 realisations; per step the same
statistics as the library (capsize test on both bounds, sum x, sum x^2,
the largest |x - x_e|, the roll maxima between upcrossings of x_e binned
into 60 bins over [0, 1.5)). No fastmath (as the Rust build: no
contraction into FMAs, no reassociation). Elements are simulated
ship-seconds (transient included): ship-hours/s = realisations * 520 *
T_phi / 3600 / seconds.

Two syntheses of the excitation, as in the Rust bench:
- "phasors": 200 rotating phasors, both half steps of an RK4 step in one
  pass, summed in four partial sums (as the Rust lanes), recomputed exactly
  every 512 half steps;
- "fft": one inverse real FFT (numpy.fft.irfft, pocketfft) per realisation
  on the half-step grid of the smallest even 2^a 3^b 5^c length, the
  frequencies rounded to the record's grid, then the RK4 reads the record.

"one core": numba.set_num_threads(1); "two cores": 2 threads (prange over
realisations). Each figure is the median (and best) of 5 timed runs after
one that compiles, in wall time, and the median in CPU time (ship-h per
CPU-second: less moved by a loaded machine); a run includes drawing the
realisations (and the FFT).

Run: python3 -m venv .venv-numba && .venv-numba/bin/pip install numba numpy
     .venv-numba/bin/python benches/seas_mc_numba.py [threads ...]
"""

import math
import sys
import time

import numba
import numpy as np

REALISATIONS = 64
PERIODS = 500.0
TRANSIENT = 20.0
STEPS = 40
N = 200
G = 9.80665
BINS = 60
MAX_RANGE = (0.0, 1.5)

# The trial ship's GZ (m) at 0, 5, ..., 90 deg (benches/seas_mc.rs).
TRIAL_GZ_M = np.array([
    0.0, 0.040993, 0.091833, 0.162443, 0.262821, 0.402228, 0.577999, 0.718013, 0.748096,
    0.669158, 0.508731, 0.292021, 0.036604, -0.244858, -0.542731, -0.849285, -1.158004,
    -1.463147, -1.759538,
])


def jonswap_shape(w, tp, gamma):
    wp = 2 * math.pi / tp
    sig = np.where(w <= wp, 0.07, 0.09)
    r = np.exp(-((w - wp) ** 2) / (2 * sig**2 * wp**2))
    return w**-5.0 * np.exp(-1.25 * (wp / w) ** 4) * gamma**r


class Sea:
    """A JONSWAP sea (m0 = Hs^2/16) and its forcing on a ship of omega0, phi_v."""

    def __init__(self, hs, tp, gamma, omega0, phi_v):
        self.tp, self.gamma, self.omega0, self.phi_v = tp, gamma, omega0, phi_v
        ww = np.linspace(0.05, 10.0, 200_001)
        s = jonswap_shape(ww, tp, gamma)
        self.c = hs * hs / 16.0 / np.trapezoid(s, ww)
        level = 0.01 * s.max()
        inside = ww[s >= level]
        self.band = (inside[0] / omega0, inside[-1] / omega0)

    def forcing_density(self, big):
        """S_F(Omega) = omega0 (Omega^2/phi_v)^2 (w^2/g)^2 S(w), w = omega0 Omega."""
        w = self.omega0 * big
        s = self.c * jonswap_shape(w, self.tp, self.gamma)
        return self.omega0 * (big**2 / self.phi_v) ** 2 * (w**2 / G) ** 2 * s


def trial_table():
    """The odd-extended GZ as Hermite pieces over x = phi/phi_v (the library's
    TabulatedGz: not-a-knot C2 slopes, power form per interval)."""
    heel = np.radians(np.arange(19) * 5.0)
    gm = TRIAL_GZ_M[1] / math.radians(5.0)
    phi = np.concatenate([-heel[:0:-1], heel])
    gz = np.concatenate([-TRIAL_GZ_M[:0:-1], TRIAL_GZ_M])
    k = np.nonzero((phi[:-1] > -1e-12) & (gz[:-1] > 0) & (gz[1:] <= 0))[0][0]
    phi_v = phi[k] + (phi[k + 1] - phi[k]) * gz[k] / (gz[k] - gz[k + 1])
    x = phi / phi_v
    r = gz / (gm * phi_v)
    n = len(x)
    h = np.diff(x)
    d = np.diff(r) / h
    a = np.zeros((n, n))
    b = np.zeros(n)
    for i in range(1, n - 1):
        a[i, i - 1], a[i, i], a[i, i + 1] = h[i], 2 * (h[i - 1] + h[i]), h[i - 1]
        b[i] = 3 * (h[i] * d[i - 1] + h[i - 1] * d[i])
    # Not-a-knot: the third derivative continuous at x_1 and x_(n-2).
    for row, (i, j) in ((0, (0, 1)), (n - 1, (n - 3, n - 2))):
        # (m_i + m_(i+1) - 2 d_i)/h_i^2 = (m_j + m_(j+1) - 2 d_j)/h_j^2
        a[row, i] += 1 / h[i] ** 2
        a[row, i + 1] += 1 / h[i] ** 2
        a[row, j] -= 1 / h[j] ** 2
        a[row, j + 1] -= 1 / h[j] ** 2
        b[row] = 2 * d[i] / h[i] ** 2 - 2 * d[j] / h[j] ** 2
    m = np.linalg.solve(a, b)
    pieces = np.empty((n - 1, 4))
    pieces[:, 0] = r[:-1]
    pieces[:, 1] = m[:-1]
    pieces[:, 2] = (3 * d - 2 * m[:-1] - m[1:]) / h
    pieces[:, 3] = (m[:-1] + m[1:] - 2 * d) / (h * h)
    hh = (x[-1] - x[0]) / (n - 1)
    # x0, xn, 1/h, h, last, r0, m0, rn, mn
    ends = np.array([x[0], x[-1], 1 / hh, hh, n - 2, r[0], m[0], r[-1], m[-1]])
    return gm, phi_v, pieces, ends


@numba.njit(cache=True, inline="always")
def poly_restoring(x, poly, pieces, ends):
    # Horner's rule from the highest coefficient (`poly` holds them
    # highest first), as the library's fold.
    acc = 0.0
    for c in poly:
        acc = acc * x + c
    return acc


@numba.njit(cache=True, inline="always")
def table_restoring(x, poly, pieces, ends):
    x0, xn = ends[0], ends[1]
    d = x - x0
    if x <= x0:
        return ends[5] + ends[6] * d
    if x >= xn:
        return ends[7] + ends[8] * (x - xn)
    i = min(max(int(d * ends[2]), 0), int(ends[4]))
    t = d - i * ends[3]
    return pieces[i, 0] + t * (pieces[i, 1] + t * (pieces[i, 2] + t * pieces[i, 3]))


@numba.njit(cache=True, inline="always")
def bin_of(x):
    b = math.floor((x - MAX_RANGE[0]) / (MAX_RANGE[1] - MAX_RANGE[0]) * BINS)
    if not b >= 0.0:
        return 0
    return min(int(b), BINS - 1)


def kernels(restoring):
    """The two Monte Carlo kernels for one restoring (compiled for it)."""

    @numba.njit(inline="always")
    def accel(x, v, f, poly, pieces, ends, damp):
        dv = v * (damp[0] + damp[1] * abs(v) + damp[2] * v * v)
        return f - dv - restoring(x, poly, pieces, ends)

    @numba.njit(inline="always")
    def rk4(x, v, h, f0, fh, f1, poly, pieces, ends, damp):
        hh = 0.5 * h
        a1 = accel(x, v, f0, poly, pieces, ends, damp)
        v2 = v + hh * a1
        a2 = accel(x + hh * v, v2, fh, poly, pieces, ends, damp)
        v3 = v + hh * a2
        a3 = accel(x + hh * v2, v3, fh, poly, pieces, ends, damp)
        v4 = v + h * a3
        a4 = accel(x + h * v3, v4, f1, poly, pieces, ends, damp)
        h6 = h / 6.0
        return (x + h6 * (v + 2.0 * v2 + 2.0 * v3 + v4),
                v + h6 * (a1 + 2.0 * a2 + 2.0 * a3 + a4))

    @numba.njit(parallel=True)
    def run_phasors(om, amp, ph, total, transient, h, model, poly, pieces, ends, damp, out,
                    hist):
        bias, lo, hi, x_e = model[1], model[2], model[3], model[4]
        hh = 0.5 * h
        for i in numba.prange(om.shape[0]):
            n = om.shape[1]
            zr = np.empty(n)
            zi = np.empty(n)
            wr = np.cos(om[i] * hh)
            wi = np.sin(om[i] * hh)
            samples, sx, sx2, max_abs, run_max, seen, capsized = 0, 0.0, 0.0, 0.0, -math.inf, False, 0
            x, v = x_e, 0.0
            f = 0.0
            for s in range(total):
                if s % 256 == 0:
                    tau = 2 * s * hh
                    f = 0.0
                    for j in range(n):
                        zr[j] = amp[i, j] * math.cos(om[i, j] * tau + ph[i, j])
                        zi[j] = amp[i, j] * math.sin(om[i, j] * tau + ph[i, j])
                        f += zr[j]
                p0 = p1 = p2 = p3 = 0.0
                q0 = q1 = q2 = q3 = 0.0
                for j in range(0, n, 4):
                    a, b, c, sn = zr[j], zi[j], wr[j], wi[j]
                    re = a * c - b * sn
                    im = a * sn + b * c
                    p0 += re
                    re2 = re * c - im * sn
                    zi[j] = re * sn + im * c
                    zr[j] = re2
                    q0 += re2
                    a, b, c, sn = zr[j + 1], zi[j + 1], wr[j + 1], wi[j + 1]
                    re = a * c - b * sn
                    im = a * sn + b * c
                    p1 += re
                    re2 = re * c - im * sn
                    zi[j + 1] = re * sn + im * c
                    zr[j + 1] = re2
                    q1 += re2
                    a, b, c, sn = zr[j + 2], zi[j + 2], wr[j + 2], wi[j + 2]
                    re = a * c - b * sn
                    im = a * sn + b * c
                    p2 += re
                    re2 = re * c - im * sn
                    zi[j + 2] = re * sn + im * c
                    zr[j + 2] = re2
                    q2 += re2
                    a, b, c, sn = zr[j + 3], zi[j + 3], wr[j + 3], wi[j + 3]
                    re = a * c - b * sn
                    im = a * sn + b * c
                    p3 += re
                    re2 = re * c - im * sn
                    zi[j + 3] = re * sn + im * c
                    zr[j + 3] = re2
                    q3 += re2
                fh = (p0 + p1) + (p2 + p3)
                f1 = (q0 + q1) + (q2 + q3)
                prev = x
                x, v = rk4(x, v, h, bias + f, bias + fh, bias + f1, poly, pieces, ends, damp)
                f = f1
                if not (x < hi and x > lo):
                    capsized = 1
                    break
                if s + 1 > transient:
                    samples += 1
                    sx += x
                    sx2 += x * x
                    max_abs = max(max_abs, abs(x - x_e))
                    if prev < x_e and x >= x_e:
                        if seen:
                            hist[i, bin_of(run_max)] += 1
                        seen = True
                        run_max = x
                    else:
                        run_max = max(run_max, x)
            out[i, 0], out[i, 1], out[i, 2], out[i, 3] = samples, sx, sx2, max_abs
            out[i, 6] = capsized

    @numba.njit(parallel=True)
    def run_records(rec, total, transient, h, model, poly, pieces, ends, damp, out, hist):
        bias, lo, hi, x_e = model[1], model[2], model[3], model[4]
        for i in numba.prange(rec.shape[0]):
            samples, sx, sx2, max_abs, run_max, seen, capsized = 0, 0.0, 0.0, 0.0, -math.inf, False, 0
            x, v = x_e, 0.0
            r = rec[i]
            for s in range(total):
                prev = x
                x, v = rk4(x, v, h, bias + r[2 * s], bias + r[2 * s + 1], bias + r[2 * s + 2],
                           poly, pieces, ends, damp)
                if not (x < hi and x > lo):
                    capsized = 1
                    break
                if s + 1 > transient:
                    samples += 1
                    sx += x
                    sx2 += x * x
                    max_abs = max(max_abs, abs(x - x_e))
                    if prev < x_e and x >= x_e:
                        if seen:
                            hist[i, bin_of(run_max)] += 1
                        seen = True
                        run_max = x
                    else:
                        run_max = max(run_max, x)
            out[i, 0], out[i, 1], out[i, 2], out[i, 3] = samples, sx, sx2, max_abs
            out[i, 6] = capsized

    return run_phasors, run_records


POLY_KERNELS = kernels(poly_restoring)
TABLE_KERNELS = kernels(table_restoring)


def fft_len(n):
    """The smallest even 2^a 3^b 5^c >= n (as the Rust record)."""
    best, p2 = None, 2
    while p2 < 2 * n:
        p3 = p2
        while p3 < 2 * n:
            p5 = p3
            while p5 < 2 * n:
                if p5 >= n and (best is None or p5 < best):
                    best = p5
                p5 *= 5
            p3 *= 3
        p2 *= 2
    return best


def components(sea, i):
    rng = np.random.default_rng([2026, i])
    band = sea.band
    dw = (band[1] - band[0]) / N
    u = rng.random(N)
    om = band[0] + (np.arange(N) + u) * dw
    amp = np.sqrt(2.0 * sea.forcing_density(om) * dw)
    ph = 2 * math.pi * rng.random(N)
    return om, amp, ph


def fft_records(comps, total, hh):
    m = fft_len(2 * total + 1)
    d_omega = 2 * math.pi / (m * hh)
    recs = np.empty((len(comps), m))
    for i, (om, amp, ph) in enumerate(comps):
        spec = np.zeros(m // 2 + 1, dtype=complex)
        np.add.at(spec, np.rint(om / d_omega).astype(int), 0.5 * amp * np.exp(1j * ph))
        recs[i] = np.fft.irfft(spec, n=m) * m
    return recs


def cases():
    w0 = 2 * math.pi / 10.0
    escape = dict(
        name="escape", t_phi=10.0, sea=Sea(1.5, 10.0, 3.3, w0, 0.8),
        model=np.array([0.0, 0.0, -1e6, 1.5, 0.0]), poly=np.array([-1.0, 1.0, 0.0]),
        pieces=np.zeros((1, 4)), ends=np.zeros(9), damp=np.array([0.1, 0.0, 0.0]))
    gm, phi_v, pieces, ends = trial_table()
    omega0 = math.sqrt(G * gm / (1.15 * 8.0 * 8.0))
    ship = dict(
        name="ship120", t_phi=2 * math.pi / omega0, sea=Sea(2.0, 12.0, 3.3, omega0, phi_v),
        model=np.array([1.0, 0.0, -1.5, 1.5, 0.0]), poly=np.zeros(1),
        pieces=pieces, ends=ends, damp=np.array([0.1, 0.0, 0.0]))
    return [escape, ship]


def main():
    h = 2 * math.pi / STEPS
    total = int(round((PERIODS + TRANSIENT) * STEPS))
    transient = int(round(TRANSIENT * STEPS))
    threads_list = [int(a) for a in sys.argv[1:]] or [1, 2]
    out = np.zeros((REALISATIONS, 7))
    hist = np.zeros((REALISATIONS, BINS), dtype=np.int64)
    for case in cases():
        sea = case["sea"]
        args = (case["model"], case["poly"], case["pieces"], case["ends"], case["damp"], out, hist)
        run_phasors, run_records = TABLE_KERNELS if case["model"][0] == 1.0 else POLY_KERNELS
        ship_h = REALISATIONS * (PERIODS + TRANSIENT) * case["t_phi"] / 3600.0
        for threads in threads_list:
            numba.set_num_threads(threads)
            for name in ("phasors", "fft"):
                times, cpus = [], []
                for rep in range(6):
                    hist[:] = 0
                    t0 = time.perf_counter()
                    c0 = time.process_time()
                    comps = [components(sea, i) for i in range(REALISATIONS)]
                    if name == "phasors":
                        om = np.array([c[0] for c in comps])
                        amp = np.array([c[1] for c in comps])
                        ph = np.array([c[2] for c in comps])
                        run_phasors(om, amp, ph, total, transient, h, *args)
                    else:
                        recs = fft_records(comps, total, 0.5 * h)
                        run_records(recs, total, transient, h, *args)
                    dt = time.perf_counter() - t0
                    dc = time.process_time() - c0
                    if rep > 0:  # the first run compiles
                        times.append(dt)
                        cpus.append(dc)
                med, best = float(np.median(times)), min(times)
                cmed = float(np.median(cpus))
                samples = out[:, 0].sum()
                var = out[:, 2].sum() / samples - (out[:, 1].sum() / samples) ** 2
                print(f"numba {case['name']} {name} {threads} thread(s): median {med * 1e3:.1f} ms "
                      f"({ship_h / med / threads:.1f} ship-h/s per core; best "
                      f"{ship_h / best / threads:.1f}; {ship_h / cmed:.1f} ship-h per CPU-s), "
                      f"roll variance {var:.3e}, "
                      f"capsizes {out[:, 6].sum():.0f}, maxima {hist.sum()}", flush=True)


if __name__ == "__main__":
    main()
