"""A sigma study: the median escape time from the high attractor of the paper's beam at 18 Hz as
the noise grows, with its 95% intervals, and the barrier U from the escape rates' slope.

    python examples/sigma_study.py --sigmas 0.0035 0.004 0.0045 0.005 --trials 200 --periods 5000

writes sigma_study.json (each run's settings: model, seed, scheme, version; its median and rate)
and, with --plot, the survival curves with their bands.
"""
import argparse
import sys

import numpy as np

import escapade
from _common import write_json


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--sigmas", type=float, nargs="+", default=[0.0035, 0.004, 0.0045, 0.005])
    p.add_argument("--Omega", type=float, default=0.9)
    p.add_argument("--trials", type=int, default=200)
    p.add_argument("--periods", type=int, default=5000)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--out", default="sigma_study.json")
    p.add_argument("--plot", help="also draw the survival curves to this picture")
    a = p.parse_args(argv)

    model = escapade.Duffing(Omega=a.Omega)
    runs, rows = [], []
    for sigma in a.sigmas:
        r = escapade.run_ensemble(model, sigma, trials=a.trials, periods=a.periods, seed=a.seed, progress=False)
        runs.append(r)
        med, rate = r.statistics.median_escape_period, r.statistics.escape_rate
        rows.append(dict(sigma=sigma, median=med.value, median_lower=med.lower, median_upper=med.upper,
                         median_reached=med.reached, escaped=r.statistics.escaped, rate=rate.rate_per_period,
                         rate_lower=rate.lower, rate_upper=rate.upper, settings=r.settings))
        upper = "beyond the horizon" if med.upper is None else f"{med.upper:.0f}"
        print(f"sigma {sigma:g}: {r.statistics.escaped}/{a.trials} escaped, median "
              f"{med.value if med.reached else 'not reached'} [95% {med.lower}, {upper}] periods")
    sig = np.array([row["sigma"] for row in rows])
    rate, lo, hi = (np.array([np.nan if row[k] is None else row[k] for row in rows], float)
                    for k in ("rate", "rate_lower", "rate_upper"))
    ok = (rate > 0) & (lo > 0) & np.isfinite(hi)
    fit = escapade.barrier_fit(sig[ok], rate[ok], rate_low=lo[ok], rate_high=hi[ok]) if ok.sum() >= 2 else None
    if fit:
        print(f"barrier from the rates: U = {fit['barrier']:.3g} [95% {fit['lower']:.3g}, {fit['upper']:.3g}]")
    write_json(a.out, dict(version=escapade.__version__, model=model.to_dict(), seed=a.seed, trials=a.trials,
                           periods=a.periods, runs=rows, barrier_fit=fit))
    if a.plot:
        import matplotlib
        matplotlib.use("Agg")
        from escapade import plot
        plot.draw(runs).savefig(a.plot, dpi=150)
    return 0


if __name__ == "__main__":
    sys.exit(main())
