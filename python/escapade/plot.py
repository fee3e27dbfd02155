"""Plots of escapade's results. ``draw(result_or_results, ax=None)`` makes the natural picture of
any result (what ``python -m escapade plot FILE...`` writes): survival curves with bands for
escape_mc runs, a basin map, a frequency response with its folds, escape paths, the barriers
against frequency. The other functions draw one kind of panel of the paper's figures each, on the
matplotlib Axes they are given, from the arrays they are given (results of the library or the data
files `python -m escapade reproduce` writes), and compute nothing themselves."""
from __future__ import annotations

import numpy as np

from ._core import F_N  # Hz: f = Omega f_n, the paper's nondimensionalisation

# The paper's basin colours: high red, low green, diverged blue; undetermined points grey.
BASIN_COLOURS = {"high": "#d62728", "low": "#2ca02c", "diverged": "#1f77b4", "undetermined": "#bbbbbb"}
# The paper marks the high attractor with a circle and the low one with a square.
ATTRACTOR_MARKERS = {"high": "o", "low": "s", "saddle": "X"}


def hz_axis(ax, f_n=F_N):
    """A secondary x axis in Hz above a nondimensional frequency axis."""
    top = ax.secondary_xaxis("top", functions=(lambda w: w * f_n, lambda f: f / f_n))
    top.set_xlabel(f"forcing frequency $f$ (Hz), $f = \\Omega \\times {f_n:g}$ Hz")
    return top


def frequency_response(ax, omega, amplitude, stable, folds=(), label=None, colour="k", f_n=F_N, branch=None):
    """A frequency response: stable points solid, unstable dashed (split into runs so that no
    line joins across a change of stability); folds (a list of (name, omega, amplitude)) marked.
    `branch` (the table's column): rows of the branches followed from branch points ("branch-1+",
    ...) are drawn as their own curves, never joined to the curve's or each other's."""
    omega, amplitude, stable = np.asarray(omega), np.asarray(amplitude), np.asarray(stable, bool)
    followed = np.array([str(b).startswith("branch-") for b in branch]) if branch is not None else None
    change = np.diff(stable.astype(int)) != 0
    apart = np.zeros(len(change), bool)  # where one followed branch ends and the next (or the curve's end) begins
    if branch is not None:
        names = np.asarray(branch, dtype=object)
        apart = (names[1:] != names[:-1]) & (followed[1:] | followed[:-1])
    cuts = np.flatnonzero(change | apart) + 1
    first = {True: True, False: True}
    for piece in np.split(np.arange(len(omega)), cuts):
        if len(piece) == 0:
            continue
        s = bool(stable[piece[0]])
        # Runs overlap by one point, so the curve stays continuous through a change of stability
        # (not across from one branch to another).
        joined = piece[-1] + 1 < len(omega) and not apart[piece[-1]]
        idx = np.r_[piece, piece[-1] + 1] if joined else piece
        name = None
        if first[s] and label:
            name = f"{label}, {'stable' if s else 'unstable'}"
            first[s] = False
        ax.plot(omega[idx], amplitude[idx], "-" if s else "--", color=colour, lw=1.6 if s else 1.1, label=name)
    for name, w, a in folds:
        ax.plot([w], [a], "D", color=colour, ms=6, mfc="white", mew=1.5)
        # jump-down sits at the top of the curve, with room above it; jump-up's label goes to the
        # empty middle of the plot, between the low and the saddle branch, with an arrow
        text = f"{name}\n$\\Omega$ = {w:.4f} ({w * f_n:.2f} Hz)"
        if name.startswith("jump-down"):
            ax.annotate(text, (w, a), textcoords="offset points", xytext=(8, 8), va="bottom", fontsize=8, color=colour)
        else:
            ax.annotate(text, (w, a), textcoords="axes fraction", xytext=(0.45, 0.3), ha="center", fontsize=8,
                        color=colour, arrowprops=dict(arrowstyle="->", color=colour, lw=0.8))
    ax.set_xlabel(r"nondimensional forcing frequency $\Omega$")
    ax.set_ylabel("first-harmonic amplitude")


def basins(ax, labels, x, v, legend, attractors=(), saddle=None, title=None, axes=("x", "v")):
    """A basin map: labels[i, j] at (x[j], v[i]) in the paper's colours (others: the colour cycle),
    attractors marked at their (x, v) points; `axes` names the slice's coordinates."""
    from matplotlib.colors import ListedColormap
    from matplotlib.patches import Patch

    colours = [BASIN_COLOURS.get(name, f"C{(k + 4) % 10}") for k, name in enumerate(legend)]
    ax.imshow(labels, origin="lower", extent=(x[0], x[-1], v[0], v[-1]), cmap=ListedColormap(colours),
              vmin=-0.5, vmax=len(legend) - 0.5, interpolation="nearest", aspect="auto")
    handles = [Patch(color=c, label=f"{n} basin" if n in ("high", "low") else n)
               for n, c in zip(legend, colours) if n != "undetermined" or np.any(labels == legend.index(n))]
    for name, point in attractors:
        h, = ax.plot(*point, ATTRACTOR_MARKERS.get(name, "o"), color="white", mec="black", ms=9, mew=1.5,
                     ls="none", label=f"{name} attractor")
        handles.append(h)
    if saddle is not None:
        h, = ax.plot(*saddle, ATTRACTOR_MARKERS["saddle"], color="yellow", mec="black", ms=9, ls="none",
                     label="saddle orbit")
        handles.append(h)
    if tuple(axes) == ("x", "v"):
        ax.set_xlabel(r"displacement $x$ (phase-0 section)")
        ax.set_ylabel(r"velocity $\dot x$")
    else:
        ax.set_xlabel(f"${axes[0]}$ (section)")
        ax.set_ylabel(f"${axes[1]}$")
    if title:
        ax.set_title(title, fontsize=10)
    return handles


def trial_norm(ax, periods, norm, escape_period, high_norm=None, low_norm=None):
    """The Euclidean norm of the section point against periods, the escape as a dashed line."""
    ax.plot(periods, norm, ".", ms=2.5, color="#444444", label="section point after each period")
    if high_norm is not None:
        ax.axhline(high_norm, color=BASIN_COLOURS["high"], lw=1, label="high attractor")
    if low_norm is not None:
        ax.axhline(low_norm, color=BASIN_COLOURS["low"], lw=1, label="low attractor")
    ax.axvline(escape_period, color="k", ls="--", lw=1.2, label=f"escape at period {escape_period}")
    ax.set_xlabel("time (forcing periods)")
    ax.set_ylabel(r"$|(x, \dot x)|$ on the phase-0 section")


def medians(ax, x, value, lower, upper, horizon, xlabel):
    """Median escape periods with their 95% intervals on a log axis; a median not reached within
    the horizon is drawn as a triangle at the horizon."""
    x, value, lower, upper = map(np.asarray, (x, value, lower, upper))
    reached = np.isfinite(value)
    up = np.where(np.isfinite(upper), upper, horizon)
    ax.errorbar(x[reached], value[reached], yerr=[value[reached] - lower[reached], up[reached] - value[reached]],
                fmt="o", color="k", capsize=3, label="median, 95% interval")
    if np.any(~reached):
        ax.plot(x[~reached], np.full((~reached).sum(), horizon), "^", color="0.5", ms=8,
                label="median beyond the horizon")
    ax.axhline(horizon, color="0.6", lw=0.8, ls=":", label=f"horizon ({horizon} periods)")
    ax.set_yscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel("median escape time (forcing periods)")


def escape_boxes(ax, groups, positions_labels, horizon, xlabel):
    """Box plots of escape periods, one per group; trials that did not escape count at the horizon
    (the box then reaches it), and each box carries the fraction that escaped."""
    data = [np.minimum(g["periods"], horizon) for g in groups]
    positions = np.arange(1, len(data) + 1)
    ax.boxplot(data, positions=positions, whis=(5, 95), showfliers=True, flierprops=dict(ms=2, alpha=0.4))
    ax.set_xticks(positions, positions_labels)
    ax.axhline(horizon, color="0.6", lw=0.8, ls=":")
    for i, g in enumerate(groups, start=1):
        ax.annotate(f"{100 * g['escaped_fraction']:.0f}%", (i, horizon), textcoords="offset points", xytext=(0, 3),
                    ha="center", fontsize=8)
    ax.set_yscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel("escape time (forcing periods)")


def survival(ax, curves, labels, colours):
    """The paper's P_H(t) (bins of 50 trials, 10 draws): mean with a band of one standard deviation."""
    for c, label, colour in zip(curves, labels, colours):
        t, m, s = np.asarray(c["time"]), np.asarray(c["mean"]), np.nan_to_num(np.asarray(c["std_dev"]))
        ax.plot(t, m, color=colour, label=label)
        ax.fill_between(t, m - s, m + s, color=colour, alpha=0.2, lw=0)
    ax.set_ylim(0, 1.02)
    ax.set_xlabel("time (forcing periods)")
    ax.set_ylabel(r"$P_H(t)$, probability of remaining high")


def log_rate(ax, sigma, rate, lower, upper, fit, minimum_action=None):
    """log lambda against 1 / sigma^2 with the fitted line log lambda = -U / sigma^2 + log C and,
    given the minimum-action barrier, a line of that slope through the lowest-noise point (the
    paper's headline comparison: the slopes must agree as sigma falls)."""
    sigma, rate, lower, upper = map(np.asarray, (sigma, rate, lower, upper))
    x = 1.0 / sigma**2
    ax.errorbar(x, np.log(rate), yerr=[np.log(rate) - np.log(lower), np.log(upper) - np.log(rate)], fmt="o",
                color="k", capsize=3, label="Monte Carlo rate, 95% interval")
    xs = np.linspace(x.min(), x.max(), 50)
    ax.plot(xs, fit["log_prefactor"] - fit["barrier"] * xs, "-", color="#d62728",
            label=f"fit: $U$ = {fit['barrier']:.3g} [{fit['lower']:.3g}, {fit['upper']:.3g}]")
    if minimum_action is not None:
        i = int(np.argmax(x))
        ax.plot(xs, np.log(rate[i]) - minimum_action * (xs - x[i]), "--", color="#1f77b4",
                label=f"minimum action: slope $-U$ = $-${minimum_action:.4g}")
    ax.set_xlabel(r"$1/\sigma^2$")
    ax.set_ylabel(r"$\log\lambda$ ($\lambda$ per forcing period)")


# Escapes out of the high attractor in red, out of the low one in blue, as in the paper's figure of
# the quasipotential against frequency.
DIRECTION_COLOURS = {"high_to_low": "#d62728", "low_to_high": "#1f77b4"}


def escape_path(ax, path_section, relaxation_section, colour, title=None):
    """A most probable escape path on the phase-0 Poincare section (one point per forcing period,
    joined), from its start attractor to where it crosses the basin boundary (a star), then the
    noise-free relaxation from there (grey, one trajectory per list entry). Draw the basins under it
    first (basins())."""
    for x, v in relaxation_section:
        ax.plot(x, v, ".-", color="0.35", lw=0.5, ms=2, alpha=0.8)
    x, v = path_section
    ax.plot(x, v, ".-", color=colour, lw=0.9, ms=3, mec="k", mew=0.2, label="most probable escape path (once a period)")
    ax.plot(x[-1:], v[-1:], "*", color="yellow", mec="k", ms=14, label="boundary crossing")
    if title:
        ax.set_title(title, fontsize=9)


def control_and_action(ax, periods, u, action, colour):
    """The control u(t) = v' - f along a path and, on a second axis, the action accumulated."""
    ax.plot(periods, u, color=colour, lw=0.6)
    ax.set_xlabel("time (forcing periods from launch)")
    ax.set_ylabel("control u = v' - f (the optimal noise)")
    twin = ax.twinx()
    twin.plot(periods, action, color="k", lw=1.2)
    twin.set_ylabel("action S(t), black")
    twin.ticklabel_format(axis="y", style="sci", scilimits=(-2, 2))
    return twin


def quasipotential(ax, f_hz, high_to_low, low_to_high, folds_hz=(), marks=()):
    """Both barriers against frequency on a log scale; folds as vertical lines; marks a list of
    (f_hz, U, label, style) for single values beside the curves."""
    ax.semilogy(f_hz, high_to_low, "o-", color=DIRECTION_COLOURS["high_to_low"], ms=4,
                label="escape from the high attractor (high -> low)")
    ax.semilogy(f_hz, low_to_high, "s-", color=DIRECTION_COLOURS["low_to_high"], ms=4,
                label="escape from the low attractor (low -> high)")
    for name, f in folds_hz:
        ax.axvline(f, color="0.5", ls=":", lw=1)
        ax.annotate(name, (f, 1), xycoords=("data", "axes fraction"), xytext=(3, -12), textcoords="offset points",
                    fontsize=8, color="0.3")
    for f, u, label, style in marks:
        ax.plot([f], [u], style, ms=9, mfc="none", mew=1.5, label=label)
    ax.set_xlabel("forcing frequency f (Hz)")
    ax.set_ylabel("quasipotential barrier U")


# --- any result: escapade.plot.draw and `python -m escapade plot FILE...` ---------------------------

def landscape(ax, record, first=0, second=1, title=None):
    """The period-1 orbits of a landscape (escapade.landscape) in the plane of two displacements'
    first-harmonic amplitudes (an array's beams 1 and 2): stable orbits filled, unstable open with
    their unstable dimension, each named; the completeness check in the title."""
    names = list(record["orbits"][0]["amplitudes"]) if record["orbits"] else []
    if len(names) <= max(first, second):
        raise ValueError("the landscape's model has fewer displacements than the plot's axes")
    kx, ky = names[first], names[second]
    groups = []  # orbits of nearly equal amplitudes (a saddle beside the high orbit) share one label
    for o in record["orbits"]:
        x, y = o["amplitudes"][kx], o["amplitudes"][ky]
        stable = o["stability"] == "stable"
        ax.plot(x, y, "o", ms=9 if stable else 7, mfc="C3" if stable else "white", mec="C3" if stable else "0.3",
                mew=1.5, zorder=3)
        label = o["name"] if stable else f"{o['name']} ({o['unstable_dimension']})"
        near = next((g for g in groups if abs(g[0] - x) < 0.06 and abs(g[1] - y) < 0.06), None)
        if near is None:
            groups.append([x, y, [label]])
        else:
            near[2].append(label)
    for x, y, labels in groups:
        ax.annotate(", ".join(labels), (x, y), textcoords="offset points", xytext=(7, 6), fontsize=8)
    ax.set_xlabel(f"amplitude of {kx}")
    ax.set_ylabel(f"amplitude of {ky}")
    check = "complete" if record["complete"] else f"orbits may be missing (index sum {record['index_sum']})"
    ax.set_title(title or f"{record['model']['kind']} at Omega = {record['Omega']:g}: "
                          f"{len(record['stable'])} stable of {len(record['orbits'])} ({check})", fontsize=9)
    ax.set_aspect("equal", adjustable="datalim")
    return ax


def _run_label(settings, varying):
    """A legend entry naming what differs between runs (sigma by default)."""
    parts = []
    for key in varying or ["sigma"]:
        model = settings.get("model") or {}  # a measured group (escapade.experiment) has no model
        value = model[key] if key in model else settings.get(key)
        parts.append(f"{key} = {value:g}" if isinstance(value, (int, float)) else f"{key} = {value}")
    return ", ".join(parts)


def survival_runs(ax, runs, labels=None, confidence=0.95):
    """Kaplan-Meier P_H(t) of one or several escape_mc runs (EnsembleResults) as steps, each with its
    pointwise band (Greenwood standard error, normal approximation at `confidence`), labelled by the
    settings that differ between the runs."""
    from statistics import NormalDist

    z = NormalDist().inv_cdf(0.5 + confidence / 2)
    if labels is None:
        keys = [k for k in ("sigma", "label", "f_hz", "Omega", "start", "scheme", "seed", "periods", "trials")
                if len({str((r["settings"].get("model") or {}).get(k, r["settings"].get(k))) for r in runs}) > 1]
        labels = [_run_label(r["settings"], keys) for r in runs]
    import matplotlib
    colours = matplotlib.colormaps["viridis"](np.linspace(0.0, 0.9, len(runs))) if len(runs) > 1 else ["k"]
    for r, label, colour in zip(runs, labels, colours):
        km = r["statistics"]["survival_kaplan_meier"]
        t, p, se = (np.asarray(km[k], float) for k in ("time", "survival", "std_error"))
        se = np.nan_to_num(se)
        ax.step(t, p, where="post", color=colour, label=label)
        ax.fill_between(t, np.clip(p - z * se, 0, 1), np.clip(p + z * se, 0, 1), step="post", color=colour,
                        alpha=0.2, lw=0)
    ax.set_ylim(0, 1.02)
    ax.set_xlabel("time (forcing periods)")
    ax.set_ylabel(r"$P(t)$, probability of not having escaped (Kaplan-Meier)")
    ax.set_title(f"Survival, {100 * confidence:.0f}% pointwise bands", fontsize=10)
    ax.legend(fontsize=8)


def destinations(ax, r):
    """Where one escape_mc run's escapes went (several destinations): each destination's cumulative
    incidence, the probability of having escaped there by t, with its share of the escapes (and its
    exact 95% interval) and rate in the legend, and the Kaplan-Meier survival above them (together
    they add up to 1)."""
    km = r["statistics"]["survival_kaplan_meier"]
    ax.step(km["time"], km["survival"], where="post", color="k", label="not escaped (Kaplan-Meier)")
    for i, d in enumerate(r["destinations"]):
        c = d["cumulative_incidence"]
        rate = d["escape_rate"]["rate_per_period"]
        share = "no escapes" if d["share"] is None else (
            f"share {d['share']:.2f} [{d['share_lower']:.2f}, {d['share_upper']:.2f}]")
        ax.step(c["time"], c["incidence"], where="post", color=f"C{i}",
                label=f"to {d['name']}: {d['escaped']} escapes, {share}" +
                      ("" if rate is None else f", rate {rate:.3g}/period"))
    ax.set_ylim(0, 1.02)
    ax.set_xlabel("time (forcing periods)")
    ax.set_ylabel("probability")
    s = r["settings"]
    ax.set_title(f"First destination from {s['start']}, sigma = {s['sigma']:g}", fontsize=10)
    ax.legend(fontsize=8, loc="center right")


def splitting_runs(ax, r):
    """One escape_rate result: each independent run's rate, their mean and its 95% interval."""
    runs = r["runs"]
    rate = r["rate"]
    ax.plot([x["run"] for x in runs], [x["rate_per_period"] for x in runs], "o", color="0.3", ms=4,
            label=f"{len(runs)} independent runs")
    ax.axhspan(rate["lower"], rate["upper"], color="C0", alpha=0.2, label="95% interval of the mean")
    ax.axhline(rate["value"], color="C0", label=f"mean {rate['value']:.4g} per period")
    ax.set_xlabel("run")
    ax.set_ylabel("escape rate per forcing period")
    s = r["settings"]
    ax.set_title(f"Splitting, sigma = {s['sigma']:g}, start {s['start']}, {s['replicas']} replicas, score {s['score']}",
                 fontsize=10)
    ax.legend(fontsize=8)


def splitting_arrhenius(ax, results):
    """Several escape_rate results: ln(rate) against 1/sigma^2 with the 95% intervals, and the
    least-squares line, whose slope is -U (rate ~ C exp(-U / sigma^2))."""
    inv = np.array([1.0 / r["settings"]["sigma"] ** 2 for r in results])
    rate = np.array([r["rate"]["value"] for r in results])
    low = np.array([max(r["rate"]["lower"], 1e-300) for r in results])
    high = np.array([r["rate"]["upper"] for r in results])
    y = np.log(rate)
    ax.errorbar(inv, y, yerr=[y - np.log(low), np.log(high) - y], fmt="o", color="C0", capsize=3,
                label="splitting (escape_rate), 95% intervals")
    slope, intercept = np.polyfit(inv, y, 1)
    grid = np.linspace(inv.min(), inv.max(), 50)
    ax.plot(grid, slope * grid + intercept, "-", color="C3", label=f"fit: U = {-slope:.4g}")
    ax.set_xlabel(r"$1/\sigma^2$")
    ax.set_ylabel("ln(escape rate per forcing period)")
    ax.set_title("Escape rate against the noise (Arrhenius)", fontsize=10)
    ax.legend(fontsize=8)


def _kind(result):
    from . import _results as R
    from ._rare import RareEventResult

    if isinstance(result, RareEventResult):
        return "escape_rate"
    from .experiment import ExperimentResult
    if isinstance(result, ExperimentResult):  # measured trials: their groups are escape_mc runs
        return "escape_mc"
    for cls, kind in ((R.EnsembleResult, "escape_mc"), (R.BasinsResult, "basins"),
                      (R.FrequencyResponseResult, "frequency_response"), (R.QuasipotentialRun, "quasipotential"),
                      (R.QuasipotentialResult, "quasipotential"), (R.PathResult, "path"),
                      (R.QuasipotentialCurveResult, "quasipotential_curve")):
        if isinstance(result, cls):
            return kind
    raise ValueError(f"no picture for a {type(result).__name__} (escape_mc, escape_rate, basins, frequency_response "
                     "and quasipotential outputs have one)")


def _frequency_response_result(ax, fr):
    c = fr["curve"]
    p = fr["settings"].get("parameter", "Omega")
    frequency_response(ax, c[p], c["amplitude"], c["stability"] == "stable",
                       folds=[(f["name"], f[p], f["first_harmonic_amplitude"]) for f in fr["folds"]],
                       label="period-1 orbits", f_n=fr["settings"].get("f_n", F_N), branch=c.get("branch"))
    ax.set_ylim(0, 1.15 * np.nanmax(c["amplitude"]))  # room above the jump-down fold's label
    if p == "Omega":
        hz_axis(ax, fr["settings"].get("f_n", F_N))
    else:
        ax.set_xlabel(p)
    ax.legend(fontsize=8)


def _basins_result(ax, b):
    from ._results import model_omega, model_state_names

    s = b["settings"]
    names = model_state_names(b["model"])
    axes = (s.get("x_axis", names[0]), s.get("v_axis", names[len(names) // 2]))
    i, j = names.index(axes[0]), names.index(axes[1])
    through = f", through {s['through']}" if s.get("through") else ""
    handles = basins(ax, b["labels"], b["x"], b["v"], list(b["legend"]),
                     [(a["name"], (a["section_point"][i], a["section_point"][j])) for a in b["attractors"]],
                     title=f"Basins at $\\Omega$ = {model_omega(b['model']):g}, section phase "
                           f"{s['section_phase']:g}{through}", axes=axes)
    ax.legend(handles=handles, fontsize=8, loc="upper right", framealpha=0.9)


def _on_section(p, Omega):
    """A path's points at the phase-0 times inside it (linear interpolation between its steps)."""
    t, period = np.asarray(p["t"]), 2 * np.pi / Omega
    ts = np.arange(np.ceil(t[0] / period), np.floor(t[-1] / period) + 1) * period
    return np.interp(ts, t, p["x"]), np.interp(ts, t, p["v"])


def _paths(ax, directions):
    """Minimum-action paths in the (x, v) plane from their start attractor to the crossing: the
    continuous path faint, its phase-0 section points (once a period) joined, as the paper draws it."""
    for q in directions:
        colour = DIRECTION_COLOURS.get(q["direction"], "k")
        for method, style in (("shooting", "-"), ("direct", "--")):
            if method in q.get("paths", {}):
                p = q["paths"][method]
                ax.plot(p["x"], p["v"], "-", color=colour, lw=0.3, alpha=0.25)
                x, v = _on_section(p, q["Omega"])
                ax.plot(x, v, style + ".", color=colour, lw=1.0, ms=3,
                        label=f"{q['direction']} ({method}, once a period), U = {q[method]['barrier']:.4g}")
        for name, key, marker in (("start", "start", "o"), ("saddle", "saddle", "X")):
            if isinstance(q.get(key), dict) and "section_point" in q[key]:
                ax.plot(*q[key]["section_point"][:2], marker, color="white", mec="k", ms=9, ls="none")
    ax.set_xlabel("displacement $x$")
    ax.set_ylabel(r"velocity $\dot x$")
    ax.set_title("Most probable escape paths (start orbit's section point: circle, saddle: cross)", fontsize=9)
    ax.legend(fontsize=7)


def draw(results, ax=None):
    """The natural picture of one or several results (escapade.load's or the API's): survival curves
    with bands for escape_mc runs (several overlaid), an escape_rate run's runs and mean (several:
    the Arrhenius plot with its fitted barrier), a basin map, a frequency response with its
    folds, escape paths, or the barriers against frequency. Several results share one picture when
    all are escape_mc runs or all escape_rate runs. Returns the matplotlib Figure."""
    import matplotlib.pyplot as plt

    results = list(results) if isinstance(results, (list, tuple)) else [results]
    results = [g for r in results for g in (r["groups"] if r.get("source") == "experiment" and "groups" in r else [r])]
    kinds = {_kind(r) for r in results}
    if len(kinds) > 1 or (len(results) > 1 and kinds not in ({"escape_mc"}, {"escape_rate"})):
        raise ValueError("several results share a picture only when all are escape_mc runs or all escape_rate runs")
    kind = kinds.pop()
    if ax is None:
        fig, ax = plt.subplots(figsize=(7.0, 5.0))
    fig = ax.figure
    r = results[0]
    if kind == "escape_mc":
        if len(results) == 1 and len(r.get("destinations") or []) > 1:
            destinations(ax, r)
        else:
            survival_runs(ax, results)
    elif kind == "escape_rate":
        if len(results) == 1:
            splitting_runs(ax, r)
        else:
            splitting_arrhenius(ax, results)
    elif kind == "basins":
        _basins_result(ax, r)
    elif kind == "frequency_response":
        _frequency_response_result(ax, r)
    elif kind == "quasipotential":
        _paths(ax, [r[d] for d in ("high_to_low", "low_to_high") if d in r] if "direction" not in r else [r])
    elif kind == "path":
        p = r["path"]
        ax.plot(p["x"], p["v"], "-", color=DIRECTION_COLOURS.get(r["direction"], "k"), lw=0.6,
                label=f"{r['direction']} ({r['method']}), action {p['action'][-1]:.4g}")
        ax.set_xlabel("displacement $x$")
        ax.set_ylabel(r"velocity $\dot x$")
        ax.legend(fontsize=8)
    else:
        f_n = F_N
        folds = [(n, r[k] * f_n) for n, k in (("jump-down", "jump_down"), ("jump-up", "jump_up")) if k in r]
        quasipotential(ax, np.asarray(r["Omega"]) * f_n, r["high_to_low"], r["low_to_high"], folds)
        ax.legend(fontsize=8)
    fig.tight_layout()
    return fig


def main(argv=None):
    """python -m escapade plot FILE... [--out PICTURE]: the natural picture of the outputs."""
    import argparse
    import pathlib

    p = argparse.ArgumentParser(prog="python -m escapade plot",
                                description="Draw any output of escapade's commands: survival curves with bands "
                                            "(one or several escape_mc runs), splitting rates (one escape_rate run, or "
                                            "several as an Arrhenius plot), a basin map, a frequency response with "
                                            "its folds, escape paths, the barriers against frequency.")
    p.add_argument("files", nargs="+", help="outputs of escape_mc, escape_rate, basins, frequency_response or quasipotential")
    p.add_argument("--out", help="the picture to write (.png, .pdf, .svg); default: FILE's name with .png")
    a = p.parse_args(argv)
    import matplotlib
    matplotlib.use("Agg")
    from ._load import load

    try:
        results = [load(f) for f in a.files]
        fig = draw(results)
    except (ValueError, OSError, KeyError) as e:
        print(f"python -m escapade plot: {e}", file=__import__("sys").stderr)
        return 2
    out = pathlib.Path(a.out) if a.out else pathlib.Path(a.files[0]).with_suffix(".png")
    if not a.out and out.resolve() == pathlib.Path(a.files[0]).resolve():
        out = out.with_name(out.stem + "_plot.png")
    # The formats a picture is written in, with the metadata keys that carry what it shows.
    key = {".png": ("Software", "Description"), ".pdf": ("Creator", "Subject"), ".svg": ("Creator", "Description")}
    problem = None
    if out.suffix.lower() not in key:
        problem = f"--out {out}: the picture's name ends in {', '.join(key)}"
    elif not out.name or out.is_dir():
        problem = f"--out {out}: a directory, not a picture's name"
    elif not out.parent.is_dir():
        problem = f"--out {out}: the folder {out.parent} does not exist"
    elif any(out.resolve() == pathlib.Path(f).resolve() for f in a.files):
        problem = f"--out {out}: it is one of the inputs"
    if problem:
        print(f"python -m escapade plot: {problem}", file=__import__("sys").stderr)
        return 2
    # The picture says what it shows: the files, and each result's model, seed, scheme and version.
    from . import __version__
    from ._json import dumps, write_atomic
    described = [{k: r.get("settings", {}).get(k, r.get(k)) for k in ("model", "sigma", "seed", "scheme", "version")
                  if k in r.get("settings", {}) or k in r} for r in results]
    text = dumps(dict(files=[str(f) for f in a.files], results=described), default=str)
    meta = dict(zip(key[out.suffix.lower()], (f"escapade {__version__}", text)))
    try:
        write_atomic(out, lambda tmp: fig.savefig(tmp, dpi=150, bbox_inches="tight", metadata=meta,
                                                  format=out.suffix.lower()[1:]))
    except OSError as e:
        print(f"python -m escapade plot: cannot write {out}: {e.strerror or e}", file=__import__("sys").stderr)
        return 2
    print(f"wrote {out}")
    return 0
