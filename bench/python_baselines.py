#!/usr/bin/env python3
"""Python baselines for escapade's Euler-Maruyama kernel.

The same work as the C++ stepper (include/escapade/sde/euler_maruyama.hpp), for the paper's model

    x'' + eta x' + alpha x + beta x^3 = F cos(Omega t) + sigma xi(t),

    eta = 0.009, alpha = 1, beta = -0.48, F = 0.007, Omega = 0.9, sigma = 0.0045,

stepped with explicit Euler-Maruyama on a whole number of steps per forcing period,
dt_eff = T / round(T / dt), T = 2 pi / Omega, dt = 1e-4 (69813 steps per period):

    a  = F cos(Omega t) - eta v - alpha x - beta x^3
    x += v dt
    v += a dt + sigma sqrt(dt) z,      z ~ N(0, 1), fresh every step and trajectory.

As in the C++ kernel, the forcing F cos(Omega k dt) is tabulated once per step of the period
(k = 0 .. steps_per_period-1) and looked up by phase, so no cos is evaluated in the loop.
Every trajectory starts at the high attractor's phase-0 section point (x, v) = (-0.389174, 0.568409).

Methods timed (wall clock, compile time excluded by a warm-up call):

  numpy-philox   numpy, vectorised over trajectories; normals from
                 np.random.Generator(np.random.Philox(seed)).standard_normal, drawn in chunks of
                 --chunk steps x trajectories. One thread (numpy's elementwise ops are serial).
  numba-serial   numba @njit, one thread, trajectory-outer / step-inner scalar loop, normals from
                 np.random.standard_normal() inside the jitted loop.
  numba-prange   numba @njit(parallel=True), prange over trajectories, run for each --threads
                 value (numba.set_num_threads); numba's generator keeps one state per thread.

For each method the generation of normals alone is timed too (ns per normal), since the normals
are most of the cost. The figure printed is ns per step per trajectory: wall time divided by
(steps x trajectories), i.e. throughput over all threads used.

Usage:
    python bench/python_baselines.py --trajectories 64 --steps 200000 --threads 1 2 --json OUT.json
"""
from __future__ import annotations

import argparse
import json
import math
import os
import platform
import statistics
import sys
import time

import numpy as np

try:
    import numba
    from numba import njit, prange

    NUMBA_ERROR = None
except Exception as exc:  # not installed, or broken against this numpy
    numba = None
    NUMBA_ERROR = f"{type(exc).__name__}: {exc}"

# --------------------------------------------------------------------------------------------
# Model and grid (the paper's parameters).

ETA, ALPHA, BETA, F, OMEGA, SIGMA = 0.009, 1.0, -0.48, 0.007, 0.9, 0.0045
DT_REQUESTED = 1e-4
X0, V0 = -0.389174, 0.568409  # high attractor, phase-0 Poincare section point


def step_grid(dt_requested: float = DT_REQUESTED) -> tuple[int, float]:
    period = 2.0 * math.pi / OMEGA
    steps_per_period = max(1, round(period / dt_requested))
    return steps_per_period, period / steps_per_period


def forcing_table(steps_per_period: int, dt: float) -> np.ndarray:
    k = np.arange(steps_per_period, dtype=np.float64)
    return F * np.cos(OMEGA * (k * dt))


# --------------------------------------------------------------------------------------------
# numpy: vectorised over trajectories, normals drawn per chunk of steps.


def em_numpy(n_traj, n_steps, table, dt, noise, seed, chunk):
    """Advance n_traj trajectories n_steps steps from (X0, V0). Returns final (x, v)."""
    gen = np.random.Generator(np.random.Philox(seed))
    period = table.size
    x = np.full(n_traj, X0)
    v = np.full(n_traj, V0)
    a = np.empty(n_traj)
    t1 = np.empty(n_traj)
    t2 = np.empty(n_traj)
    zbuf = np.empty((chunk, n_traj))
    eta, alpha, beta = ETA, ALPHA, BETA
    mul, sub = np.multiply, np.subtract
    phase = 0
    done = 0
    while done < n_steps:
        count = min(chunk, n_steps - done)
        z = zbuf[:count]
        gen.standard_normal(out=z)
        z *= noise  # noise * z, same rounding as scaling inside the step
        for s in range(count):
            f = table[phase]
            phase += 1
            if phase == period:
                phase = 0
            # a = ((f - eta v) - alpha x) - ((beta x) x) x, the C++ evaluation order
            mul(v, eta, out=a)
            sub(f, a, out=a)
            mul(x, alpha, out=t1)
            a -= t1
            mul(x, beta, out=t1)
            t1 *= x
            t1 *= x
            a -= t1
            # x += v dt
            mul(v, dt, out=t2)
            x += t2
            # v += a dt + noise z
            a *= dt
            a += z[s]
            v += a
        done += count
    return x, v


def normals_numpy(n_normals, n_traj, seed, chunk):
    """Draw n_normals standard normals in (chunk, n_traj) blocks. Returns the count drawn."""
    gen = np.random.Generator(np.random.Philox(seed))
    buf = np.empty((chunk, n_traj))
    block = chunk * n_traj
    drawn = 0
    while drawn < n_normals:
        gen.standard_normal(out=buf)
        drawn += block
    return drawn


# --------------------------------------------------------------------------------------------
# numba kernels.

if numba is not None:

    @njit(cache=False)
    def _seed_numba(seed):
        np.random.seed(seed)

    @njit(cache=False)
    def _em_numba_serial(n_traj, n_steps, table, dt, noise, eta, alpha, beta, x0, v0, out_x, out_v):
        period = table.size
        for j in range(n_traj):
            x = x0
            v = v0
            phase = 0
            for k in range(n_steps):
                f = table[phase]
                phase += 1
                if phase == period:
                    phase = 0
                a = f - eta * v - alpha * x - beta * x * x * x
                x += v * dt
                v += a * dt + noise * np.random.standard_normal()
            out_x[j] = x
            out_v[j] = v

    @njit(cache=False, parallel=True)
    def _em_numba_prange(n_traj, n_steps, table, dt, noise, eta, alpha, beta, x0, v0, out_x, out_v):
        period = table.size
        for j in prange(n_traj):
            x = x0
            v = v0
            phase = 0
            for k in range(n_steps):
                f = table[phase]
                phase += 1
                if phase == period:
                    phase = 0
                a = f - eta * v - alpha * x - beta * x * x * x
                x += v * dt
                v += a * dt + noise * np.random.standard_normal()
            out_x[j] = x
            out_v[j] = v

    @njit(cache=False)
    def _normals_numba_serial(n_normals):
        s = 0.0
        for _ in range(n_normals):
            s += np.random.standard_normal()
        return s

    @njit(cache=False, parallel=True)
    def _normals_numba_prange(n_blocks, per_block):
        s = 0.0
        for b in prange(n_blocks):
            t = 0.0
            for k in range(per_block):
                t += np.random.standard_normal()
            s += t
        return s


def em_numba(parallel, n_traj, n_steps, table, dt, noise):
    out_x = np.empty(n_traj)
    out_v = np.empty(n_traj)
    kernel = _em_numba_prange if parallel else _em_numba_serial
    kernel(n_traj, n_steps, table, dt, noise, ETA, ALPHA, BETA, X0, V0, out_x, out_v)
    return out_x, out_v


# --------------------------------------------------------------------------------------------
# Timing helpers.


def timed(fn, repeats):
    """Run fn() `repeats` times; returns (list of seconds, last result)."""
    times, result = [], None
    for _ in range(repeats):
        t0 = time.perf_counter()
        result = fn()
        times.append(time.perf_counter() - t0)
    return times, result


def summarise(times, per):
    """ns per unit: median and best over the repeats."""
    return {
        "median_ns": statistics.median(times) / per * 1e9,
        "min_ns": min(times) / per * 1e9,
        "seconds": times,
    }


def sanity_check(steps_per_period, dt, table, have_numba):
    """sigma = 0: one forcing period from the section point must come back near it, and numpy
    and numba (same operation order, no fast-math) must agree to rounding."""
    x_np, v_np = em_numpy(1, steps_per_period, table, dt, 0.0, seed=1, chunk=4096)
    out = {
        "steps": steps_per_period,
        "numpy_return": [float(x_np[0]), float(v_np[0])],
        "numpy_return_distance": float(math.hypot(x_np[0] - X0, v_np[0] - V0)),
    }
    if have_numba:
        x_nb, v_nb = em_numba(False, 1, steps_per_period, table, dt, 0.0)
        out["numba_return"] = [float(x_nb[0]), float(v_nb[0])]
        out["numpy_vs_numba_max_abs_diff"] = float(max(abs(x_nb[0] - x_np[0]), abs(v_nb[0] - v_np[0])))
    return out


# --------------------------------------------------------------------------------------------


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--trajectories", type=int, default=64, help="trajectories per run (default 64)")
    p.add_argument("--steps", type=int, default=200_000, help="steps per trajectory (default 200000)")
    p.add_argument("--numpy-steps", type=int, default=None,
                   help="steps per trajectory for the numpy row only (default: --steps)")
    p.add_argument("--threads", type=int, nargs="+", default=[1, 2], help="thread counts (default 1 2)")
    p.add_argument("--repeats", type=int, default=7, help="timed repeats per figure; median reported (default 7)")
    p.add_argument("--chunk", type=int, default=256, help="numpy: steps of normals drawn per block (default 256)")
    p.add_argument("--normals", type=int, default=None,
                   help="normals drawn for the generation-only timings (default: trajectories x steps)")
    p.add_argument("--seed", type=int, default=20240601)
    p.add_argument("--dt", type=float, default=DT_REQUESTED, help="requested step (default 1e-4)")
    p.add_argument("--no-check", action="store_true", help="skip the sigma = 0 one-period sanity check")
    p.add_argument("--json", metavar="OUT.json", help="also write the figures as JSON")
    args = p.parse_args(argv)

    if args.trajectories < 1 or args.steps < 1 or args.repeats < 1 or args.chunk < 1:
        p.error("--trajectories, --steps, --repeats and --chunk must be positive")
    numpy_steps = args.numpy_steps if args.numpy_steps is not None else args.steps
    n_normals = args.normals if args.normals is not None else args.trajectories * args.steps
    threads = sorted(set(t for t in args.threads if t >= 1))

    steps_per_period, dt = step_grid(args.dt)
    table = forcing_table(steps_per_period, dt)
    noise = SIGMA * math.sqrt(dt)
    n = args.trajectories

    have_numba = numba is not None
    print(f"numpy {np.__version__}" + (f", numba {numba.__version__}" if have_numba else ""), flush=True)
    if not have_numba:
        print(f"numba not importable ({NUMBA_ERROR}); skipping numba rows", flush=True)
    print(f"dt_eff = {dt:.12g} ({steps_per_period} steps per period), trajectories = {n}, "
          f"steps = {args.steps} (numba) / {numpy_steps} (numpy), repeats = {args.repeats}", flush=True)

    rows, notes = [], []

    # ---- numpy (single thread).
    # Normals alone, in the same (chunk, trajectories) blocks the stepper draws.
    normals_numpy(args.chunk * n, n, args.seed, args.chunk)  # warm-up
    block = args.chunk * n
    n_np_normals = max(block, (n_normals // block) * block)
    t_norm, _ = timed(lambda: normals_numpy(n_np_normals, n, args.seed, args.chunk), args.repeats)
    np_normals = summarise(t_norm, n_np_normals)
    em_numpy(n, min(numpy_steps, 2 * args.chunk), table, dt, noise, args.seed, args.chunk)  # warm-up
    t_step, (xf, vf) = timed(lambda: em_numpy(n, numpy_steps, table, dt, noise, args.seed, args.chunk),
                             args.repeats)
    rows.append({
        "method": "numpy-philox", "threads": 1, "steps": numpy_steps, "trajectories": n,
        "step": summarise(t_step, numpy_steps * n), "normal": np_normals, "normals_drawn": n_np_normals,
        "final_mean_x": float(np.mean(xf)), "final_mean_v": float(np.mean(vf)),
    })
    if any(t > 1 for t in threads):
        notes.append("numpy rows are single-threaded only (elementwise ufuncs run on one thread)")

    # ---- numba.
    if have_numba:
        max_threads = numba.config.NUMBA_NUM_THREADS
        # Warm-up calls compile every kernel before anything is timed.
        _seed_numba(args.seed)
        em_numba(False, 2, 10, table, dt, noise)
        em_numba(True, 2, 10, table, dt, noise)
        _normals_numba_serial(10)
        _normals_numba_prange(2, 10)

        # Serial (1 thread).
        if 1 in threads:
            _seed_numba(args.seed)
            t_norm, _ = timed(lambda: _normals_numba_serial(n_normals), args.repeats)
            nb_normals = summarise(t_norm, n_normals)
            _seed_numba(args.seed)
            t_step, (xf, vf) = timed(lambda: em_numba(False, n, args.steps, table, dt, noise), args.repeats)
            rows.append({
                "method": "numba-serial", "threads": 1, "steps": args.steps, "trajectories": n,
                "step": summarise(t_step, args.steps * n), "normal": nb_normals, "normals_drawn": n_normals,
                "final_mean_x": float(np.mean(xf)), "final_mean_v": float(np.mean(vf)),
            })

        # prange over trajectories, each requested thread count.
        for nt in threads:
            if nt > max_threads:
                notes.append(f"numba-prange with {nt} threads skipped: NUMBA_NUM_THREADS = {max_threads}")
                continue
            numba.set_num_threads(nt)
            _normals_numba_prange(nt, 10)  # spin the pool up at this width
            per_block = max(1, n_normals // n)
            t_norm, _ = timed(lambda: _normals_numba_prange(n, per_block), args.repeats)
            nb_normals = summarise(t_norm, n * per_block)
            t_step, (xf, vf) = timed(lambda: em_numba(True, n, args.steps, table, dt, noise), args.repeats)
            rows.append({
                "method": "numba-prange", "threads": nt, "steps": args.steps, "trajectories": n,
                "step": summarise(t_step, args.steps * n), "normal": nb_normals, "normals_drawn": n * per_block,
                "final_mean_x": float(np.mean(xf)), "final_mean_v": float(np.mean(vf)),
            })
        numba.set_num_threads(max_threads)
        try:
            threading_layer = numba.threading_layer()
        except Exception:
            threading_layer = None
    else:
        max_threads, threading_layer = None, None

    check = None if args.no_check else sanity_check(steps_per_period, dt, table, have_numba)

    # ---- Report.
    print()
    header = f"{'method':<14} {'threads':>7} {'ns/step/traj':>13} {'(best)':>8} {'ns/normal':>10} {'(best)':>8}"
    print(header)
    print("-" * len(header))
    for r in rows:
        print(f"{r['method']:<14} {r['threads']:>7d} {r['step']['median_ns']:>13.2f} {r['step']['min_ns']:>8.2f} "
              f"{r['normal']['median_ns']:>10.2f} {r['normal']['min_ns']:>8.2f}")
    print("(median over repeats, best in brackets; wall time / (steps x trajectories), all threads together)")
    for note in notes:
        print("note:", note)
    if check is not None:
        line = (f"sigma=0 check: one period from ({X0}, {V0}) returns to "
                f"({check['numpy_return'][0]:.6f}, {check['numpy_return'][1]:.6f}), "
                f"distance {check['numpy_return_distance']:.2e}")
        if "numpy_vs_numba_max_abs_diff" in check:
            line += f"; numpy vs numba max |diff| {check['numpy_vs_numba_max_abs_diff']:.1e}"
        print(line)

    if args.json:
        doc = {
            "benchmark": "python_baselines",
            "description": "Euler-Maruyama steps of the noisy forced Duffing oscillator, ns per step per trajectory",
            "versions": {
                "python": platform.python_version(),
                "numpy": np.__version__,
                "numba": numba.__version__ if have_numba else None,
                "llvmlite": __import__("llvmlite").__version__ if have_numba else None,
            },
            "numba_error": NUMBA_ERROR,
            "numba_num_threads": max_threads,
            "numba_threading_layer": threading_layer,
            "machine": {"platform": platform.platform(), "processor": platform.processor(),
                        "cpu_count": os.cpu_count()},
            "settings": {
                "model": {"eta": ETA, "alpha": ALPHA, "beta": BETA, "F": F, "Omega": OMEGA, "sigma": SIGMA},
                "dt_requested": args.dt, "dt_eff": dt, "steps_per_period": steps_per_period,
                "x0": X0, "v0": V0, "trajectories": n, "steps_numba": args.steps, "steps_numpy": numpy_steps,
                "threads": threads, "repeats": args.repeats, "chunk": args.chunk, "seed": args.seed,
                "forcing": "tabulated per step of the period, as in the C++ kernel",
                "numpy_rng": "numpy.random.Generator(Philox).standard_normal",
                "numba_rng": "np.random.standard_normal in jitted code (numba's per-thread generator)",
            },
            "results": rows,
            "notes": notes,
            "sigma0_check": check,
            "command": " ".join([os.path.basename(sys.executable)] + sys.argv),
        }
        with open(args.json, "w") as fh:
            json.dump(doc, fh, indent=2)
        print(f"wrote {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
