"""escapade's basins of attraction beside a plain scipy solve_ivp loop over a small grid, in the same run.

The paper's model at Omega = 0.9 on the box [-1.5, 1.5]^2: escapade's 1000 x 1000 grid (and 401 x
401) with 1 and 2 threads; scipy (DOP853, rtol 1e-8) follows each point of a 12 x 12 grid period by
period until it is within the same capture balls or past |x| = 10. Prints seconds per grid point
and the ratio.

    ./scripts/build.sh && .venv/bin/python bench/basins.py
"""
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp

import escapade


def scipy_basins(model, n, attractors):
    T = model.period

    def rhs(t, y):
        return [y[1], model.F * np.cos(model.Omega * t) - model.eta * y[1] - model.alpha * y[0] - model.beta * y[0] ** 3]

    labels = np.zeros((n, n), dtype=np.uint8)
    axis = np.linspace(-1.5, 1.5, n)
    for i, v in enumerate(axis):
        for j, x in enumerate(axis):
            y, label = np.array([x, v]), 3
            for period in range(3000):
                if not np.all(np.isfinite(y)) or abs(y[0]) > 10:
                    label = 2
                    break
                inside = [k for k, a in enumerate(attractors) if np.linalg.norm(y - a["section_point"]) < a["capture_radius"]]
                if inside:
                    label = inside[0]
                    break
                sol = solve_ivp(rhs, (period * T, (period + 1) * T), y, method="DOP853", rtol=1e-8, atol=1e-10)
                if sol.status != 0:
                    label = 2
                    break
                y = sol.y[:, -1]
            labels[i, j] = label
    return labels


def main():
    model = escapade.Duffing()
    rows = []
    for n in (401, 1000):
        for threads in (1, 2):
            t0 = time.perf_counter()
            r = escapade.basins(model, nx=n, nv=n, threads=threads)
            rows.append((f"escapade {n}x{n}", threads, time.perf_counter() - t0, n * n))
    small = 12
    t0 = time.perf_counter()
    scipy_basins(model, small, r["attractors"])
    rows.append((f"scipy solve_ivp {small}x{small}", 1, time.perf_counter() - t0, small * small))
    per_point_scipy = rows[-1][2] / rows[-1][3]
    print(f"{'method':<26} {'threads':>7} {'seconds':>9} {'us/point':>10} {'scipy / this':>13}")
    for name, threads, seconds, points in rows:
        per_point = seconds / points
        print(f"{name:<26} {threads:>7d} {seconds:>9.2f} {1e6 * per_point:>10.2f} {per_point_scipy / per_point:>13.0f}")
    print("target: 1000 x 1000 at Omega = 0.9 in under one minute on 2 cores")
    return 0


if __name__ == "__main__":
    sys.exit(main())
