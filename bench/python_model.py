"""A Python model's cost per step beside the compiled model's, in one run: the paper's Duffing as
the compiled `duffing`, as the run-time polynomial, as a Python function compiled by numba and as
the same function interpreted (escapade.python_model). The same Monte Carlo for each (from the
high attractor, sigma = 0.0015, where no trial escapes in the run; 1024 steps a period for
Euler-Maruyama, 128 for ou-strang), timed less the set-up; the interpreted
function's cost per call through the engine, from one orbit solve (its set-up alone takes
minutes). Ratios are the figures to read (the machine is shared and noisy).

    .venv/bin/python bench/python_model.py [--threads 1] [--json out.json]
"""
import argparse
import json
import math
import platform
import time

import numpy as np

import escapade

PAPER = dict(eta=0.009, alpha=1.0, beta=-0.48, F=0.007, Omega=0.9)
SIGMA = 0.0015
STEPS = {"euler-maruyama": 1024, "ou-strang": 128}  # the explicit scheme is unstable at 128


def beam(x, v, theta, eta, alpha, beta, F):
    return F * np.cos(theta) - eta * v - alpha * x - beta * x**3


def ns_per_step(model, trials, periods, scheme, threads, repeats):
    kw = dict(trials=trials, periods=periods, seed=1, progress=False, scheme=scheme, steps_per_period=STEPS[scheme],
              threads=threads)
    escapade.run_ensemble(model, SIGMA, **dict(kw, trials=min(trials, 4), periods=2))  # set-up, warm
    best = math.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        r = escapade.run_ensemble(model, SIGMA, **kw)
        t1 = time.perf_counter()
        if any(o != "censored" for o in r["trials"]["outcome"]):
            raise RuntimeError("a trial escaped or diverged: the steps are not trials x periods x steps")
        # The set-up alone (the orbit search), subtracted: a run of one step a trial.
        escapade.run_ensemble(model, SIGMA, **dict(kw, periods=1, trials=1))
        t2 = time.perf_counter()
        best = min(best, (t1 - t0) - (t2 - t1))
    return 1e9 * best / (trials * periods * STEPS[scheme])


def interpreted_ns_per_call(model, counter, point):
    """The interpreted function's cost per call through the engine, from one Newton solve (RK4 on
    the variational equations: every call is the engine's): its Monte Carlo's per-step cost with
    the explicit scheme (one call a step), without running its set-up, which takes minutes."""
    counter[0] = 0
    t0 = time.perf_counter()
    escapade.shoot(model, point, steps_per_period=256)
    return 1e9 * (time.perf_counter() - t0) / counter[0]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--json")
    args = ap.parse_args()
    counter = [0]

    def counted(x, v, theta, eta, alpha, beta, F):
        counter[0] += 1
        return F * math.cos(theta) - eta * v - alpha * x - beta * x * x * x
    models = [
        ("compiled duffing", escapade.Duffing()),
        ("run-time polynomial", escapade.polynomial("tests/data/duffing_polynomial.json")),
        ("python, numba", escapade.python_model(beam, parameters=PAPER, jit=True)),
    ]
    rows = []
    for scheme in ("euler-maruyama", "ou-strang"):
        base = None
        for name, model in models:
            ns = ns_per_step(model, 128, 4000 * 128 // STEPS[scheme], scheme, args.threads, 3)
            base = base or ns
            rows.append({"model": name, "scheme": scheme, "threads": args.threads, "ns_per_step": ns,
                         "ratio_to_compiled": ns / base})
            print(f"{scheme:15s} {name:22s} {ns:10.1f} ns/step  {ns / base:8.1f} x compiled", flush=True)
        if scheme == "euler-maruyama":
            slow = escapade.python_model(counted, parameters=PAPER, jit=False)
            high = {o["name"]: o for o in escapade.landscape(models[0][1])["orbits"]}["high"]["section_point"]
            ns = min(interpreted_ns_per_call(slow, counter, high) for _ in range(3))
            rows.append({"model": "python, interpreted (per call)", "scheme": scheme, "threads": 1,
                         "ns_per_step": ns, "ratio_to_compiled": ns / base})
            print(f"{scheme:15s} {'python, interpreted':22s} {ns:10.1f} ns/call  {ns / base:8.1f} x compiled",
                  flush=True)
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"machine": platform.processor() or platform.machine(), "version": escapade.__version__,
                       "rows": rows}, f, indent=1)


if __name__ == "__main__":
    main()
