"""escapade's continued frequency response beside the tool a user would otherwise script: shooting
with scipy (solve_ivp DOP853 + fsolve) at each frequency of a sweep, in the same run.

    ./scripts/build.sh && .venv/bin/python bench/continuation.py
"""
import json
import pathlib
import subprocess
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import fsolve

ROOT = pathlib.Path(__file__).resolve().parents[1]
ETA, ALPHA, BETA, F = 0.009, 1.0, -0.48, 0.007


def scipy_orbit(omega, guess):
    T = 2 * np.pi / omega

    def rhs(t, y):
        return [y[1], F * np.cos(omega * t) - ETA * y[1] - ALPHA * y[0] - BETA * y[0] ** 3]

    def residual(y0):
        return solve_ivp(rhs, (0, T), y0, method="DOP853", rtol=1e-10, atol=1e-12).y[:, -1] - y0

    return fsolve(residual, guess, xtol=1e-11)


def main():
    out = subprocess.run([str(ROOT / "build" / "bench" / "bench_frequency_response")], capture_output=True, text=True,
                         check=True).stdout
    ours = json.loads(out.strip().splitlines()[-1])
    # scipy: a natural-parameter sweep along the low branch, each orbit from the previous one.
    omegas = np.linspace(0.75, 0.97, 45)
    guess = np.array([0.02, 0.0])
    t0 = time.perf_counter()
    for w in omegas:
        guess = scipy_orbit(w, guess)
    scipy_seconds = time.perf_counter() - t0
    per_point_scipy = scipy_seconds / len(omegas)
    per_point_ours = ours["seconds"] / ours["points"]
    print(f"escapade: whole curve [0.75, 1.05], {ours['points']} points through both folds (refined), "
          f"{ours['seconds']:.3f} s on one core ({1e3 * per_point_ours:.2f} ms per point)")
    print(f"scipy shooting (solve_ivp DOP853 + fsolve), low branch only, {len(omegas)} points: {scipy_seconds:.2f} s "
          f"({1e3 * per_point_scipy:.1f} ms per point); it cannot pass a fold")
    print(f"per point: escapade {per_point_scipy / per_point_ours:.0f}x faster; folds at Omega = {ours['folds']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
