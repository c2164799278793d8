"""The numba peer of benches/seas_mc.rs (not part of CI).

The same brute-force Monte Carlo, timed the same way: the escape equation
x'' + 0.1 x' + x - x^2 = F(tau) (zeta = 0.05) in a JONSWAP sea (Hs = 1.5 m,
Tp = 10 s, gamma = 3.3; phi_v = 0.8 rad, r = 1, omega0 = 2 pi / 10 s),
200 components (frequencies jittered in equal bins, amplitudes
sqrt(2 S_F dOmega), uniform phases), classical RK4 with 40 steps per natural
period, from rest, 20 periods of transient then 500 of exposure, 64
realisations; per step the same event checks (capsize bound x >= 1.5, the
sums for the variance, the largest |x|, the upcrossings of x_e = 0 that
close each roll cycle). Elements are simulated ship-seconds (transient
included): ship-hours/s = realisations * 520 * 10 s / 3600 / seconds.

Two syntheses of the excitation, as in the Rust bench:
- "phasors": 200 rotating phasors summed per half step, recomputed exactly
  every 512 half steps;
- "fft": one inverse real FFT (numpy.fft.irfft) per realisation on the
  half-step grid, the frequencies rounded to the record's grid, then the
  RK4 reads the record.

The band: the library takes the band holding all but 1% of the sea's
energy; here [0.6, 2.5] omega_p (about the same; the work does not depend
on the band). "one core": numba.set_num_threads(1); "two cores": 2 threads
(prange over realisations).

Run: python3 -m venv .venv-numba && .venv-numba/bin/pip install numba numpy
     .venv-numba/bin/python benches/seas_mc_numba.py
"""

import math
import time

import numba
import numpy as np

REALISATIONS = 64
PERIODS = 500.0
TRANSIENT = 20.0
T_PHI = 10.0
STEPS = 40
N = 200
G = 9.80665


def jonswap(w, hs, tp, gamma):
    wp = 2 * math.pi / tp
    sig = np.where(w <= wp, 0.07, 0.09)
    r = np.exp(-((w - wp) ** 2) / (2 * sig**2 * wp**2))
    return w**-5.0 * np.exp(-1.25 * (wp / w) ** 4) * gamma**r


_WW = np.linspace(0.05, 10.0, 200_001)
# The normalisation m0 = Hs^2/16, once (as the library's spectrum).
C_NORM = 1.5 * 1.5 / 16.0 / np.trapezoid(jonswap(_WW, 1.5, 10.0, 3.3), _WW)


def forcing_density(omega, hs=1.5, tp=10.0, gamma=3.3, phi_v=0.8):
    """S_F(Omega) = omega0 (Omega^2/phi_v)^2 (w^2/g)^2 S(w), w = omega0 Omega."""
    w0 = 2 * math.pi / T_PHI
    c = C_NORM
    w = w0 * omega
    return w0 * (omega**2 / phi_v) ** 2 * (w**2 / G) ** 2 * c * jonswap(w, hs, tp, gamma)


def components(i, band):
    rng = np.random.default_rng([2026, i])
    dw = (band[1] - band[0]) / N
    om = band[0] + (np.arange(N) + rng.random(N)) * dw
    amp = np.sqrt(2.0 * forcing_density(om) * dw)
    ph = 2 * math.pi * rng.random(N)
    return om, amp, ph


@numba.njit(fastmath=False, cache=True)
def rhs_a(x, v, f):
    return f - 0.1 * v - (x - x * x)


@numba.njit(cache=True)
def rk4(x, v, h, f0, fh, f1):
    k1x, k1v = v, rhs_a(x, v, f0)
    k2x, k2v = v + 0.5 * h * k1v, rhs_a(x + 0.5 * h * k1x, v + 0.5 * h * k1v, fh)
    k3x, k3v = v + 0.5 * h * k2v, rhs_a(x + 0.5 * h * k2x, v + 0.5 * h * k2v, fh)
    k4x, k4v = v + h * k3v, rhs_a(x + h * k3x, v + h * k3v, f1)
    return (x + h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x),
            v + h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v))


@numba.njit(cache=True)
def stats_step(s, transient, x, prev, acc):
    # acc: [samples, sum_x, sum_x2, max_abs, cycles, running_max]
    if s > transient:
        acc[0] += 1.0
        acc[1] += x
        acc[2] += x * x
        acc[3] = max(acc[3], abs(x))
        if prev < 0.0 and x >= 0.0:
            acc[4] += 1.0
            acc[5] = x
        else:
            acc[5] = max(acc[5], x)


@numba.njit(parallel=True, cache=True)
def run_phasors(om, amp, ph, total, transient, h, out):
    hh = 0.5 * h
    for i in numba.prange(om.shape[0]):
        n = om.shape[1]
        zr = np.empty(n)
        zi = np.empty(n)
        wr = np.cos(om[i] * hh)
        wi = np.sin(om[i] * hh)
        acc = np.zeros(6)
        x, v = 0.0, 0.0
        f = 0.0
        for s in range(total):
            if s % 256 == 0:
                tau = 2 * s * hh
                f = 0.0
                for j in range(n):
                    zr[j] = amp[i, j] * math.cos(om[i, j] * tau + ph[i, j])
                    zi[j] = amp[i, j] * math.sin(om[i, j] * tau + ph[i, j])
                    f += zr[j]
            fh = 0.0
            for j in range(n):
                a, b = zr[j], zi[j]
                zr[j] = a * wr[j] - b * wi[j]
                zi[j] = a * wi[j] + b * wr[j]
                fh += zr[j]
            f1 = 0.0
            for j in range(n):
                a, b = zr[j], zi[j]
                zr[j] = a * wr[j] - b * wi[j]
                zi[j] = a * wi[j] + b * wr[j]
                f1 += zr[j]
            prev = x
            x, v = rk4(x, v, h, f, fh, f1)
            f = f1
            if not x < 1.5:
                break
            stats_step(s + 1, transient, x, prev, acc)
        out[i, :] = acc


@numba.njit(parallel=True, cache=True)
def run_records(rec, total, transient, h, out):
    for i in numba.prange(rec.shape[0]):
        acc = np.zeros(6)
        x, v = 0.0, 0.0
        for s in range(total):
            prev = x
            x, v = rk4(x, v, h, rec[i, 2 * s], rec[i, 2 * s + 1], rec[i, 2 * s + 2])
            if not x < 1.5:
                break
            stats_step(s + 1, transient, x, prev, acc)
        out[i, :] = acc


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


def fft_records(comps, total, hh):
    m = fft_len(2 * total + 1)
    d_omega = 2 * math.pi / (m * hh)
    recs = np.empty((len(comps), m))
    for i, (om, amp, ph) in enumerate(comps):
        spec = np.zeros(m // 2 + 1, dtype=complex)
        np.add.at(spec, np.rint(om / d_omega).astype(int), 0.5 * amp * np.exp(1j * ph))
        recs[i] = np.fft.irfft(spec, n=m) * m
    return recs


def main():
    h = 2 * math.pi / STEPS
    total = int(round((PERIODS + TRANSIENT) * STEPS))
    transient = int(round(TRANSIENT * STEPS))
    wp = 2 * math.pi / 10.0
    w0 = 2 * math.pi / T_PHI
    band = (0.6 * wp / w0, 2.5 * wp / w0)
    ship_h = REALISATIONS * (PERIODS + TRANSIENT) * T_PHI / 3600.0
    out = np.zeros((REALISATIONS, 6))

    def draw():
        comps = [components(i, band) for i in range(REALISATIONS)]
        return comps, np.array([c[0] for c in comps]), np.array([c[1] for c in comps]), \
            np.array([c[2] for c in comps])

    for threads in (1, 2):
        numba.set_num_threads(threads)
        for name in ("phasors", "fft"):
            best = math.inf
            for rep in range(4):
                t0 = time.perf_counter()
                comps, om, amp, ph = draw()
                if name == "phasors":
                    run_phasors(om, amp, ph, total, transient, h, out)
                else:
                    recs = fft_records(comps, total, 0.5 * h)
                    run_records(recs, total, transient, h, out)
                dt = time.perf_counter() - t0
                if rep > 0:  # the first run compiles
                    best = min(best, dt)
            var = (out[:, 2].sum() / out[:, 0].sum()) - (out[:, 1].sum() / out[:, 0].sum()) ** 2
            print(f"numba {name} {threads} thread(s): {best * 1e3:.1f} ms per run, "
                  f"{ship_h / best:.1f} ship-hours/s ({ship_h / best / threads:.1f} per core), "
                  f"roll variance {var:.3e}, samples {out[:, 0].sum():.0f}")


if __name__ == "__main__":
    main()
