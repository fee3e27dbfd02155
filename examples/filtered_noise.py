"""A filtered-noise study: escapes of the paper's beam at 18 Hz driven by white noise, by an
Ornstein-Uhlenbeck force of correlation time tau_c (duffing_ou) and by a band-pass force
(duffing_bandpass), all at one sigma. sigma keeps its meaning across the models (the OU force's
correlation integrates to sigma^2; the band-pass force has white noise's density at omega_c),
so differences come from the spectrum alone: an OU force of long tau_c has density
sigma^2 / (1 + (Omega tau_c)^2) near the response and escapes far more slowly.

    python examples/filtered_noise.py --sigma 0.0065 --tau-c 0.05 0.5 2 --bandwidth 0.5 --trials 100

writes filtered_noise.json (each run's model, settings and statistics).
"""
import argparse
import sys

import escapade
from _common import write_json


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--sigma", type=float, default=0.0065)
    p.add_argument("--tau-c", type=float, nargs="*", default=[0.05, 0.5, 2.0])
    p.add_argument("--bandwidth", type=float, nargs="*", default=[0.5], help="band-pass widths, centred at Omega")
    p.add_argument("--trials", type=int, default=100)
    p.add_argument("--periods", type=int, default=1000)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--out", default="filtered_noise.json")
    a = p.parse_args(argv)

    models = [("white", escapade.Duffing())]
    models += [(f"ou tau_c={t:g}", escapade.DuffingOU(tau_c=t)) for t in a.tau_c]
    models += [(f"bandpass b={b:g}", escapade.DuffingBandpass(omega_c=0.9, bandwidth=b)) for b in a.bandwidth]
    runs = []
    for label, model in models:
        r = escapade.run_ensemble(model, a.sigma, trials=a.trials, periods=a.periods, seed=a.seed, progress=False)
        st = r.statistics
        print(f"{label:>16}: {st.escaped}/{a.trials} escaped, median "
              f"{st.median_escape_period.value if st.median_escape_period.reached else 'not reached'}")
        runs.append(dict(label=label, model=model.to_dict(), settings=r.settings, statistics=r.statistics))
    write_json(a.out, dict(version=escapade.__version__, sigma=a.sigma, seed=a.seed, trials=a.trials,
                           periods=a.periods, runs=runs))
    return 0


if __name__ == "__main__":
    sys.exit(main())
