"""The calibration sigma_E -> sigma: maximum likelihood on the censored escape periods of the
experiment against the model's escape-time distributions over a sigma grid that escapade
simulates (run_ensemble, escape_mc's validated default scheme), the curves across sigma fitted
jointly with the map (_likelihood.py), so that the intervals carry the grid's own Monte Carlo
error as well as the experiment's."""
from __future__ import annotations

import math

import numpy as np
from scipy import stats

from .._results import Result, model_omega
from ._likelihood import Frequency, model_quantile, trial_statistics
from ._maps import MAPS, PARAMETERS, Fitter, Problem, map_parameters, parametrization, profile_interval, \
    start_coordinates
from ._results import CalibrationResult

SOURCE = "experiment"
LIKELIHOOD = ("escape periods: P(T > t0) = exp(-H0(sigma)) (early escapes as one binomial outcome), then a constant "
              "hazard 1 - exp(-lambda(sigma)) per period; log lambda and log H0 each linear in (1, (sigma_r/sigma)^2 - "
              "1, log(sigma/sigma_r)) (Arrhenius with a power-law prefactor), sigma_r the grid's geometric mean; "
              "t0 escape_mc's tail start; fitted jointly on the simulated grid and the experiment")

COMPARISON = ("the experiment's log-likelihood given each noise model's grid: the joint maximum over the curves and "
              "the map less the grid's own maximum; AIC = 2 k - 2 log L, k the map's parameters (fixed_curves: the "
              "experiment under the grid-only curves, which charges the grid's Monte Carlo error to the model)")


class CalibrationGrid(Result):
    """The model's escape trials over a sigma grid (simulate_grid or grid_from_runs): 'model',
    'noise_model' (its name in the comparison), 'scheme', 'steps_per_period', 'seed', 'trials',
    'periods', 'version', and 'runs' (per sigma and frequency: sigma, f_hz, Omega, tail_start, the
    trials' outcome and periods, the median with its interval)."""

    def summary(self) -> str:
        sig = sorted({r["sigma"] for r in self["runs"]})
        return (f"{self['noise_model']}: {len(self['runs'])} runs, sigma {sig[0]:g} to {sig[-1]:g}, "
                f"{self['scheme']}, seed {self['seed']}")


def _run_record(run, f_n):
    s, st, t = run["settings"], run["statistics"], run["trials"]
    return dict(sigma=float(s["sigma"]), Omega=float(model_omega(s["model"])), f_hz=float(model_omega(s["model"])) * f_n,
                tail_start=float(s["tail_start"]), periods=int(s["periods"]), seed=int(s["seed"]),
                trials=dict(outcome=np.asarray(t["outcome"]), periods=np.asarray(t["periods"], np.int64)),
                median=dict(st["median_escape_period"]), escaped=int(st["escaped"]), censored=int(st["censored"]),
                diverged=int(st["diverged"]))


def grid_from_runs(runs, *, name=None, f_n=20.0):
    """A CalibrationGrid from escape_mc runs (run_ensemble's results, or escapade.load of escape_mc's
    summaries with their trials CSV beside them), all of one model but for sigma and Omega."""
    from .. import __version__

    runs = list(runs)
    if not runs:
        raise ValueError("a calibration grid needs at least one escape_mc run")
    for r in runs:
        if "trials" not in r or r["trials"] is None:
            raise ValueError("an escape_mc run without its trials (load its summary with the trials CSV beside it)")
    first = runs[0]["settings"]
    model = {k: v for k, v in first["model"].items() if k != "Omega"}
    for r in runs[1:]:
        s = r["settings"]
        other = {k: v for k, v in s["model"].items() if k != "Omega"}
        if other != model or s["scheme"] != first["scheme"] or s["steps_per_period"] != first["steps_per_period"]:
            raise ValueError("the grid's runs must share the model (all but Omega), the scheme and the step")
    kind = model["kind"]
    return CalibrationGrid(source=SOURCE, kind="calibration_grid", version=__version__,
                           noise_model=name or (kind if kind != "duffing_ou" else
                                                f"duffing_ou tau_c={model['tau_c']:g}"),
                           model=model, scheme=first["scheme"], steps_per_period=first["steps_per_period"],
                           dt_eff=first["dt_eff"], seed=sorted({int(r["settings"]["seed"]) for r in runs}),
                           trials=sorted({int(r["settings"]["trials"]) for r in runs}),
                           periods=sorted({int(r["settings"]["periods"]) for r in runs}), f_n=f_n,
                           runs=[_run_record(r, f_n) for r in runs])


def grid_from_table(sigma, outcome, periods, *, tail_start, model, noise_model=None, scheme="ou-strang",
                    steps_per_period=128, seed=None, f_hz=18.0, f_n=20.0, horizon=None):
    """A CalibrationGrid from simulated trials held as arrays (sigma, outcome, period of each
    trial; tail_start the rate's tail start escape_mc reported): trials simulated elsewhere, or
    stored (the tests' synthetic.npz)."""
    from .. import __version__, escape_statistics

    sigma, outcome, periods = np.asarray(sigma, float), np.asarray(outcome), np.asarray(periods, np.int64)
    model = dict(model)
    runs = []
    for s in sorted(set(sigma.tolist())):
        sel = sigma == s
        h = int(horizon or periods[sel].max())
        st = escape_statistics(list(outcome[sel]), periods[sel], tail_start=float(tail_start), horizon=h)
        runs.append(dict(sigma=float(s), Omega=f_hz / f_n, f_hz=float(f_hz), tail_start=float(tail_start), periods=h,
                         seed=seed, trials=dict(outcome=outcome[sel], periods=periods[sel]),
                         median=dict(st["median_escape_period"]), escaped=int(st["escaped"]),
                         censored=int(st["censored"]), diverged=int(st["diverged"])))
    return CalibrationGrid(source=SOURCE, kind="calibration_grid", version=__version__,
                           noise_model=noise_model or model.get("kind", "model"), model=model, scheme=scheme,
                           steps_per_period=steps_per_period, dt_eff=None, seed=[seed],
                           trials=sorted({len(r["trials"]["periods"]) for r in runs}),
                           periods=sorted({r["periods"] for r in runs}), f_n=f_n, runs=runs)


def simulate_grid(model, sigmas, *, frequencies_hz=None, trials=400, periods=5000, seed=2, f_n=20.0, name=None,
                  progress=False, **scheme):
    """The model's escape trials at each sigma (and each forcing frequency, default the model's
    Omega f_n) by run_ensemble with escape_mc's default scheme (or scheme=, steps_per_period=,
    dt=): a CalibrationGrid. The seed should differ from any the experiment's synthetic data used."""
    from .. import run_ensemble

    sigmas = sorted(float(s) for s in sigmas)
    if len(sigmas) < 3:
        raise ValueError("the grid needs at least 3 sigmas (its curves have 3 coefficients each)")
    if any(not (s > 0 and math.isfinite(s)) for s in sigmas):
        raise ValueError("the grid's sigmas must be positive")
    freqs = [model.Omega * f_n] if frequencies_hz is None else [float(f) for f in frequencies_hz]
    runs = []
    for f in freqs:
        m = model.replace(Omega=f / f_n)
        for s in sigmas:
            runs.append(run_ensemble(m, s, trials=trials, periods=periods, seed=seed, progress=progress, **scheme))
    return grid_from_runs(runs, name=name, f_n=f_n)


def _close(a, b):
    return math.isclose(a, b, rel_tol=1e-6, abs_tol=0.0)


def build_problem(experiment, grid, labels=None):
    """The joint likelihood's data from an ExperimentResult and a CalibrationGrid: per frequency in
    both, the grid's runs and the experiment's groups with a numeric noise label. Returns
    (Problem, the labels' sigma_E, the frequencies' records, the groups not used and why)."""
    groups = experiment["groups"]
    used, not_used = [], []
    for g in groups:
        s = g["settings"]
        if s.get("sigma_E") is None or not math.isfinite(s["sigma_E"]) or s["sigma_E"] <= 0:
            not_used.append(dict(label=s["label"], f_hz=s["f_hz"], reason="the noise label is not a positive number"))
        elif labels is not None and str(s["label"]) not in {str(x) for x in labels}:
            not_used.append(dict(label=s["label"], f_hz=s["f_hz"], reason="not among the labels asked for"))
        elif not any(_close(r["f_hz"], s["f_hz"]) for r in grid["runs"]):
            not_used.append(dict(label=s["label"], f_hz=s["f_hz"], reason="the grid has no runs at this frequency"))
        else:
            used.append(g)
    if not used:
        raise ValueError("no group of the experiment can be calibrated: " +
                         "; ".join(f"{n['label']} at {n['f_hz']:g} Hz: {n['reason']}" for n in not_used))
    E = np.array(sorted({float(g["settings"]["sigma_E"]) for g in used}))
    label_names = {float(g["settings"]["sigma_E"]): str(g["settings"]["label"]) for g in used}
    freqs = []
    for f in sorted({g["settings"]["f_hz"] for g in used}):
        runs = sorted([r for r in grid["runs"] if _close(r["f_hz"], f)], key=lambda r: r["sigma"])
        if len(runs) < 3:
            raise ValueError(f"the grid has {len(runs)} sigmas at {f:g} Hz; the curves need at least 3")
        t0 = float(min(r["tail_start"] for r in runs))
        t0 = math.floor(t0)
        per_trial = [trial_statistics(r["trials"]["outcome"], r["trials"]["periods"], t0) for r in runs]
        grid_stats = np.array([p.sum(0) for p in per_trial])
        gs = [g for g in used if _close(g["settings"]["f_hz"], f)]
        exp_stats = np.array([trial_statistics(g["trials"]["outcome"], g["trials"]["periods"], t0).sum(0) for g in gs])
        index = [int(np.flatnonzero(E == float(g["settings"]["sigma_E"]))[0]) for g in gs]
        fr = Frequency([r["sigma"] for r in runs], grid_stats, exp_stats)
        freqs.append(dict(f_hz=f, t0=t0, frequency=fr, runs=runs, groups=gs, index=index, per_trial=per_trial))
    problem = Problem([x["frequency"] for x in freqs], [x["index"] for x in freqs])
    return problem, E, [label_names[e] for e in E], freqs, not_used


def free_start(problem, E):
    """Per-label sigmas maximising each label's likelihood under the grid-only curves (a start)."""
    sig = np.full(len(E), np.nan)
    for fr, ix in zip(problem.frequencies, problem.label_index):
        coefs, _, _ = fr.grid_only()
        grid = np.exp(np.linspace(np.log(fr.grid_sigma.min() / 2), np.log(fr.grid_sigma.max() * 2), 400))
        for g, j in enumerate(ix):
            vals = [fr.experiment_value(np.full(1, s), coefs, fr.exp_stats[g:g + 1]) for s in grid]
            if np.isnan(sig[j]):
                sig[j] = grid[int(np.argmax(vals))]
    return sig


def fit_map(problem, E, kind, *, confidence=0.95, intervals=True, free_sigma=None, exp_stats=None, grid_stats=None):
    """One map's maximum likelihood, its parameters' and the calibrated sigmas' profile intervals."""
    fitter = Fitter(problem, exp_stats, grid_stats)
    if free_sigma is None:
        free_sigma = free_start(problem, E)
    par = parametrization(kind, E)
    best, u, coefs, ok = fitter.maximise(par, start_coordinates(kind, E, free_sigma))
    sigma = par.sigma(u)
    out = dict(kind=kind, log_likelihood=best, converged=bool(ok), coordinates=u, curves=coefs,
               k=len(u), sigma_hat=sigma)
    named = map_parameters(kind, u, E)
    params = {}
    for name in PARAMETERS[kind]:
        v = named[name]
        entry = dict(value=v)
        if intervals:
            lo, hi, notes = profile_interval(fitter, kind, E, name, v, best, u, confidence,
                                             positive=name in ("gain", "scale"),
                                             scale=None if v != 0 else 1e-4)
            entry.update(lower=lo, upper=hi)
            if notes:
                entry["notes"] = notes
        params[name] = entry
    if "reference_sigma_E" in named:
        params["reference_sigma_E"] = dict(value=named["reference_sigma_E"])
    out["parameters"] = params
    per_label = []
    for j in range(len(E)):
        entry = dict(sigma_E=float(E[j]), value=float(sigma[j]))
        if intervals:
            if kind == "proportional":
                g = params["gain"]
                entry.update(lower=None if g.get("lower") is None else g["lower"] * E[j],
                             upper=None if g.get("upper") is None else g["upper"] * E[j])
            else:
                lo, hi, notes = profile_interval(fitter, kind, E, ("sigma", j), float(sigma[j]), best, u,
                                                 confidence)
                entry.update(lower=lo, upper=hi)
                if notes:
                    entry["notes"] = notes
        per_label.append(entry)
    out["sigma"] = per_label
    return out


def least_squares_medians(freqs, E, kind="proportional"):
    """The paper's fit: the map minimising the squared differences of log median escape periods,
    the experiment's against the simulated ones interpolated in sigma (piecewise linear in log
    median against sigma, as the paper's figure draws them). Only labels whose median is reached
    in both take part. Returns the map's parameters and each label's own sigma (the inverse of the
    interpolated curve at its median)."""
    from scipy import optimize

    pts, per_label = [], []
    for fr in freqs:
        runs = [r for r in fr["runs"] if r["median"]["reached"]]
        s = np.array([r["sigma"] for r in runs])
        m = np.log([r["median"]["value"] for r in runs])
        for g, j in zip(fr["groups"], fr["index"]):
            med = g["statistics"]["median_escape_period"]
            if not med["reached"] or len(runs) < 2:
                per_label.append(dict(label=g["settings"]["label"], f_hz=fr["f_hz"], sigma_E=float(E[j]), value=None,
                                      reason="median not reached" if not med["reached"] else "grid medians too few"))
                continue
            y = math.log(med["value"])
            pts.append((j, y, s, m))
            # the interpolated curve falls with sigma; its inverse at y (None outside the grid)
            order = np.argsort(m)
            inv = float(np.interp(y, m[order], s[order])) if m.min() <= y <= m.max() else None
            per_label.append(dict(label=g["settings"]["label"], f_hz=fr["f_hz"], sigma_E=float(E[j]), value=inv,
                                  gain=None if inv is None else inv / float(E[j]),
                                  reason=None if inv is not None else "median outside the grid's medians"))
    if not pts:
        return dict(kind=kind, parameters=None, per_label=per_label, reason="no label has a median to fit")

    def cost(u):
        sig = parametrization(kind, E).sigma(u)
        if np.any(sig <= 0):
            return 1e300
        return sum((y - np.interp(sig[j], s, m)) ** 2 for j, y, s, m in pts)

    free = np.array([np.nan] * len(E))
    for d in per_label:
        if d["value"] is not None:
            free[int(np.flatnonzero(E == d["sigma_E"])[0])] = d["value"]
    ok = np.isfinite(free)
    if ok.sum() == 0:
        return dict(kind=kind, parameters=None, per_label=per_label, reason="no label's median inside the grid")
    start = start_coordinates(kind, E[ok], free[ok]) if kind != "free" else np.log(np.where(ok, free, np.nanmean(free)))
    if kind == "power":  # start_coordinates' scale refers to the used labels' reference
        Er_all, Er_ok = np.exp(np.mean(np.log(E))), np.exp(np.mean(np.log(E[ok])))
        start[0] += start[1] * math.log(Er_all / Er_ok)
    res = optimize.minimize(cost, start, method="Nelder-Mead", options=dict(xatol=1e-10, fatol=1e-14, maxiter=4000))
    return dict(kind=kind, parameters={k: v for k, v in map_parameters(kind, res.x, E).items()},
                sum_of_squares=float(res.fun), labels_used=sorted({int(j) for j, *_ in pts}),
                per_label=per_label)


def _lr(big, small, dof):
    stat = max(0.0, 2.0 * (big["log_likelihood"] - small["log_likelihood"]))
    return dict(statistic=stat, dof=dof, p_value=float(stats.chi2.sf(stat, dof)))


def _goodness_of_fit(fr):
    """The grid-only curves against each grid sigma's own rates: deviance, dof, p-value."""
    coefs, value, ok = fr.grid_only()
    S = fr.grid_stats
    saturated = 0.0
    for A, B in ((S[:, 2], S[:, 3]), (S[:, 0], S[:, 1])):
        with np.errstate(divide="ignore", invalid="ignore"):
            p = np.where(A + B > 0, A / (A + B), 0.0)  # the per-period probability at each sigma alone
            saturated += float(np.sum(np.where(A > 0, A * np.log(np.where(p > 0, p, 1.0)), 0.0)
                                      + np.where(B > 0, B * np.log(np.where(p < 1, 1 - p, 1.0)), 0.0)))
    dof = 2 * len(fr.grid_sigma) - 6
    dev = max(0.0, 2.0 * (saturated - value))
    return coefs, dict(deviance=dev, dof=dof, p_value=float(stats.chi2.sf(dev, dof)) if dof > 0 else None,
                       converged=bool(ok))


def _given_grid(freqs, E, start, resampled=None):
    """The experiment's log-likelihood given the grid under the proportional map: the joint maximum
    less the grid's own (resampled: per frequency, the grid's statistics to use instead)."""
    frs = [Frequency(fr["frequency"].grid_sigma, fr["frequency"].grid_stats if resampled is None else resampled[i],
                     fr["frequency"].exp_stats, fr["frequency"].sigma_r) for i, fr in enumerate(freqs)]
    problem = Problem(frs, [fr["index"] for fr in freqs])
    best, _, _, _ = Fitter(problem).maximise(parametrization("proportional", E), start)
    return best - sum(f.grid_only()[1] for f in frs)


def _comparison_spread(models_data, draws, seed):
    """The grids' Monte Carlo error in the noise-model comparison: each grid's trials resampled
    (with replacement, per sigma) `draws` times; the standard deviation of each model's
    log-likelihood given its grid, and of each model's difference from the others'."""
    rng = np.random.default_rng(seed)
    values = {name: [] for name in models_data}
    for _ in range(draws):
        for name, (freqs, E, start) in models_data.items():
            res = [np.array([rng.multinomial(len(p), np.full(len(p), 1.0 / len(p))) @ p for p in fr["per_trial"]])
                   for fr in freqs]
            values[name].append(_given_grid(freqs, E, start, res))
    return {name: np.asarray(v) for name, v in values.items()}


def calibrate(experiment, grids, *, maps=MAPS, confidence=0.95, labels=None, least_squares=True,
              comparison_draws=40, seed=0):
    """The map sigma_E -> sigma by maximum likelihood on the experiment's censored escape periods
    against each noise model's simulated grid (a CalibrationGrid, or a dict name -> grid: white and
    filtered noise side by side).

    For each noise model and map (proportional, affine, power, free): the parameters with profile-
    likelihood intervals at `confidence`, each label's calibrated sigma with its interval, the
    log-likelihood and AIC; likelihood-ratio tests of the constant gain (proportional) against the
    power law, the affine map and free sigmas; the paper's least squares on log medians; the
    curves' fit to their own grid (deviance). 'comparison' says which noise model predicts the
    experiment better: the experiment's log-likelihood under each model's curves fitted to its
    simulations alone, maximised over the map, and its AIC. Returns a CalibrationResult.
    """
    from .. import __version__

    if isinstance(grids, CalibrationGrid) or (isinstance(grids, dict) and "runs" in grids):
        grids = {grids["noise_model"]: grids}
    maps = list(maps)
    for m in maps:
        if m not in MAPS:
            raise ValueError(f"unknown map {m!r} (one of {', '.join(MAPS)})")
    if "proportional" not in maps:
        maps.insert(0, "proportional")
    if not (0 < confidence < 1):
        raise ValueError("confidence must be in (0, 1)")
    models, comparison, models_data = {}, {}, {}
    for name, grid in grids.items():
        problem, E, label_names, freqs, not_used = build_problem(experiment, grid, labels)

        free_sigma = free_start(problem, E)
        fits = {}
        for kind in maps:
            if kind in ("affine", "power") and len(E) < 3:
                fits[kind] = dict(kind=kind, skipped="needs at least 3 labels (2 parameters and a test)")
                continue
            fits[kind] = fit_map(problem, E, kind, confidence=confidence, free_sigma=free_sigma)
        models_data[name] = (freqs, E, fits["proportional"]["coordinates"])
        tests = {}
        for other, dof in (("power", 1), ("affine", 1), ("free", len(E) - 1)):
            if other in fits and "skipped" not in fits[other] and dof > 0:
                tests[f"constant_gain_against_{other}"] = _lr(fits[other], fits["proportional"], dof)
        record_maps = {}
        for kind, f in fits.items():
            if "skipped" in f:
                record_maps[kind] = f
                continue
            exp_ll = sum(fr["frequency"].experiment_value(f["sigma_hat"][fr["index"]], c)
                         for fr, c in zip(freqs, f["curves"]))
            record_maps[kind] = dict(parameters=f["parameters"], log_likelihood=f["log_likelihood"],
                                     experiment_log_likelihood=exp_ll, k=f["k"],
                                     aic=2 * f["k"] - 2 * f["log_likelihood"],
                                     converged=f["converged"],
                                     sigma=[dict(s, label=label_names[j]) for j, s in enumerate(f["sigma"])],
                                     extrapolated=_extrapolated(f["sigma_hat"], freqs))
        # what the experiment adds to the model's own grid: the joint maximum less the grid's alone
        # (the curves refitted, so the grid's Monte Carlo error is not charged to the model), and,
        # beside it, the experiment under the grid-only curves (which charges it)
        grid_alone = sum(fr["frequency"].grid_only()[1] for fr in freqs)
        predictive = {}
        for kind in maps:
            if kind not in fits or "skipped" in fits[kind]:
                continue
            fixed = _predictive(freqs, E, kind, fits[kind]["coordinates"])
            given = fits[kind]["log_likelihood"] - grid_alone
            k = fits[kind]["k"]
            predictive[kind] = dict(log_likelihood=given, aic=2 * k - 2 * given, k=k,
                                    fixed_curves=dict(log_likelihood=fixed["log_likelihood"], aic=fixed["aic"]))
        curve_records = []
        for fr, c in zip(freqs, fits["proportional"]["curves"]):
            grid_coefs, gof = _goodness_of_fit(fr["frequency"])
            meds = [r["median"] for r in fr["runs"]]
            curve_records.append(dict(f_hz=fr["f_hz"], t0=fr["t0"], sigma_r=fr["frequency"].sigma_r,
                                      sigmas=[r["sigma"] for r in fr["runs"]],
                                      simulated_medians=dict(
                                          value=[m["value"] if m["reached"] else None for m in meds],
                                          lower=[m["lower"] for m in meds], upper=[m["upper"] for m in meds],
                                          reached=[bool(m["reached"]) for m in meds],
                                          horizon=[r["periods"] for r in fr["runs"]],
                                          trials=[len(r["trials"]["periods"]) for r in fr["runs"]]),
                                      joint_tail=c[0], joint_early=c[1], grid_tail=grid_coefs[0],
                                      grid_early=grid_coefs[1], goodness_of_fit=gof))
        ls = {k: least_squares_medians(freqs, E, k) for k in ("proportional", "free")} if least_squares else None
        models[name] = dict(grid=_grid_summary(grid), labels=label_names, sigma_E=E, maps=record_maps, tests=tests,
                            curves=curve_records, least_squares=ls, predictive=predictive, not_used=not_used,
                            frequencies=[fr["f_hz"] for fr in freqs])
        comparison[name] = {k: dict(log_likelihood=v["log_likelihood"], aic=v["aic"],
                                    fixed_curves=v["fixed_curves"]) for k, v in predictive.items()}
    best = min(((n, k) for n in comparison for k in comparison[n]), key=lambda nk: comparison[nk[0]][nk[1]]["aic"])
    others = [(comparison[n][k]["aic"] - comparison[best[0]][best[1]]["aic"], n) for n in comparison
              for k in comparison[n] if n != best[0]]
    spread = None
    if others and comparison_draws > 0:
        # the proportional map's log-likelihood given each grid, redrawn with the grids resampled:
        # the AIC difference's Monte Carlo error from the grids' finite trials
        draws = _comparison_spread(models_data, comparison_draws, seed)
        spread = {f"{best[0]} - {n}": float(np.std(2 * (draws[best[0]] - draws[n]), ddof=1))
                  for n in comparison if n != best[0]}
    if not others:
        verdict = "one noise model only"
    else:
        margin, runner = min(others)
        sd = spread[f"{best[0]} - {runner}"] if spread else 0.0
        if margin >= 2 and margin >= 2 * sd:
            verdict = f"{best[0]} fits better than {runner} (AIC lower by {margin:.1f}, the grids' error {sd:.1f})"
        else:
            verdict = (f"the data and grids do not tell {best[0]} and {runner} apart (AIC lower by {margin:.1f}, "
                       f"the grids' error {sd:.1f}: a difference under 2, or under twice that error)")
    record = dict(source=SOURCE, kind="calibration", version=__version__,
                  settings=dict(confidence=confidence, maps=maps, likelihood=LIKELIHOOD,
                                interval="profile likelihood: 2 (max log L - profile log L) <= chi-square(1) quantile; "
                                         "the curves are profiled too, so the grid's Monte Carlo error is included"),
                  models=models,
                  comparison=dict(criterion=COMPARISON,
                                  by_model=comparison, best=best[0], best_map=best[1], verdict=verdict,
                                  grid_error=dict(aic_difference_sd=spread, draws=comparison_draws, seed=seed,
                                                  how="each grid's trials resampled per sigma, the proportional map "
                                                      "refitted") if spread else None,
                                  delta_aic={f"{n} {k}": comparison[n][k]["aic"] - comparison[best[0]][best[1]]["aic"]
                                             for n in comparison for k in comparison[n]}))
    return CalibrationResult(record)


def _extrapolated(sigma, freqs):
    lo = min(min(r["sigma"] for r in fr["runs"]) for fr in freqs)
    hi = max(max(r["sigma"] for r in fr["runs"]) for fr in freqs)
    return bool(np.any(sigma < lo) or np.any(sigma > hi))


def _predictive(freqs, E, kind, start):
    """The experiment's log-likelihood under the grid-only curves, maximised over the map."""
    from scipy import optimize

    coefs = [fr["frequency"].grid_only()[0] for fr in freqs]
    par = parametrization(kind, E)

    def neg(u):
        sig = par.sigma(u)
        if np.any(~np.isfinite(sig)) or np.any(sig <= 0):
            return 1e300
        return -sum(fr["frequency"].experiment_value(sig[fr["index"]], c) for fr, c in zip(freqs, coefs))

    res = optimize.minimize(neg, np.asarray(start, float), method="Nelder-Mead",
                            options=dict(xatol=1e-9, fatol=1e-9, maxiter=4000))
    k = len(start)
    return dict(log_likelihood=float(-res.fun), aic=2 * k + 2 * float(res.fun), k=k,
                parameters=map_parameters(kind, res.x, E), sigma=par.sigma(res.x))


def _grid_summary(grid):
    keys = ("noise_model", "model", "scheme", "steps_per_period", "dt_eff", "seed", "trials", "periods", "version")
    return dict({k: grid[k] for k in keys if k in grid}, sigmas=sorted({r["sigma"] for r in grid["runs"]}),
                f_hz=sorted({r["f_hz"] for r in grid["runs"]}))


def model_median(calibration, name, f_hz, sigma):
    """The median escape period of the noise model `name` at sigma from its jointly fitted curves."""
    m = calibration["models"][name]
    c = next(c for c in m["curves"] if _close(c["f_hz"], f_hz))
    return model_quantile((np.asarray(c["joint_tail"]), np.asarray(c["joint_early"])), sigma, c["sigma_r"], c["t0"])


__all__ = ["CalibrationGrid", "calibrate", "simulate_grid", "grid_from_runs", "grid_from_table"]
