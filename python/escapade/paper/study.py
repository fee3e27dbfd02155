"""The study: every figure by name (FIGURES), reproduce() that makes them with report.md, and the
command line of `python -m escapade reproduce`."""
from __future__ import annotations

import os
import sys
import time

from . import basins, monte_carlo, quasipotential, rare, response
from .context import Context
from .report import write_report

# Figure name (its files' stem, and --only's) -> the function that makes it. Each computes what it
# needs through the Context, saves NAME.png, NAME.pdf, NAME.npz and NAME.json, and returns a Record
# for report.md: adding a figure is adding a function here (and its paper figure in report.py).
FIGURES = {
    "frequency_response": response.fig_frequency_response,
    "basins_18hz": basins.fig_basins_18hz,
    "basins_frequencies": basins.fig_basins_frequencies,
    "trial_norm": monte_carlo.fig_trial,
    "escape_vs_sigma": monte_carlo.fig_median_sigma,
    "survival_vs_sigma": monte_carlo.fig_survival_sigma,
    "survival_vs_frequency": monte_carlo.fig_survival_frequency,
    "escape_vs_frequency": monte_carlo.fig_boxes_frequency,
    "log_rate_vs_inverse_sigma2": monte_carlo.fig_log_rate,
    "escape_paths": quasipotential.fig_escape_paths,
    "quasipotential_vs_frequency": quasipotential.fig_quasipotential_frequency,
    "rare_event_arrhenius": rare.fig_rare_arrhenius,
}


def reproduce(out, quick=False, only=None, progress=None, paper_scheme=False):
    """Makes the figures (all, or those named in `only`) in `out`; returns their Records.
    paper_scheme: the Monte Carlo with the paper's explicit Euler-Maruyama at dt = 1e-4."""
    import matplotlib
    matplotlib.use("Agg")  # headless: files only
    ctx = Context(out, "quick" if quick else "paper", progress, paper_scheme)
    figures = [f for name, f in FIGURES.items() if not only or name in only]
    ctx.plan([name for name, f in FIGURES.items() if f in figures])
    from .._progress import _in_notebook
    show = (sys.stderr.isatty() or _in_notebook()) if progress is None else progress
    if show and ctx.planned_trial_periods() > 0:
        try:
            from tqdm.auto import tqdm
            ctx.overall = tqdm(total=ctx.planned_trial_periods(), desc="Monte Carlo", unit="trial-period",
                               unit_scale=True, dynamic_ncols=True)
        except ImportError:
            pass
    t0 = time.perf_counter()
    records = []
    try:  # on Ctrl-C (KeyboardInterrupt from the run in progress) the report lists what was made
        for f in figures:
            t = time.perf_counter()
            rec = f(ctx)
            assert rec.name in FIGURES and FIGURES[rec.name] is f  # one name for the files and --only
            rec.numbers["seconds"] = round(time.perf_counter() - t, 2)
            records.append(rec)
            print(f"reproduce: {rec.name} ({rec.numbers['seconds']:.1f} s)", file=sys.stderr, flush=True)
    finally:
        if ctx.overall is not None:
            ctx.overall.close()
        write_report(out, records, ctx, time.perf_counter() - t0)
    return records


def main(argv=None):
    import argparse
    p = argparse.ArgumentParser(prog="python -m escapade reproduce",
                                description="Make the paper's simulation figures (PNG, PDF, data, report.md).")
    p.add_argument("--out", required=True, help="output folder (created)")
    p.add_argument("--quick", action="store_true", help="reduced sizes: a few minutes on two cores")
    p.add_argument("--only", nargs="+", metavar="FIGURE",
                   choices=list(FIGURES), help="make only these figures, of: " + ", ".join(FIGURES))
    p.add_argument("--paper-scheme", action="store_true",
                   help="the Monte Carlo with the paper's explicit Euler-Maruyama at dt = 1e-4 (its own numbers; slower)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    a = p.parse_args(argv)
    os.makedirs(a.out, exist_ok=True)
    try:
        records = reproduce(a.out, quick=a.quick, only=a.only, progress=False if a.no_progress else None,
                            paper_scheme=a.paper_scheme)
    except KeyboardInterrupt:
        print("reproduce: interrupted; report.md lists the figures made", file=sys.stderr)
        return 130
    print(f"wrote {len(records)} figures and report.md to {a.out}")
    return 0
