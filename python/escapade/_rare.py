"""Rare escapes: escape rates by adaptive multilevel splitting (escape_rate), with a progress bar
and a result object like run_ensemble's."""
from __future__ import annotations

from . import _core
from ._api import _ESCAPE, _grid, _names
from ._progress import progress_callback
from ._results import Result


class RareEventResult(Result):
    """escape_rate's summary: 'settings' (model, sigma, scheme, grid, seed, score, replicas, kill,
    runs, start_level, burn_in, version), 'problem', 'start_set', 'rate' {rate_per_period, value,
    standard_error, lower, upper, confidence, runs}, 'probability', 'excursion_rate', 'iterations',
    'trajectories', 'steps' (periods stepped), 'runs' (one record per independent run),
    'interrupted', 'warnings' (what makes the estimate less than it seems), 'wall_seconds'. Rates
    are per forcing period; the rate is None when a run stopped at max_iterations."""

    def summary(self) -> str:
        s, r = self["settings"], self["rate"]

        def g(v, spec):
            return "undefined" if v is None else format(v, spec)
        text = (f"sigma={s['sigma']:g}, start {s['start']}, score {s['score']}: rate {g(r['value'], '.4g')} per period "
                f"[95% CI {g(r['lower'], '.4g')}, {g(r['upper'], '.4g')}], p {g(self['probability']['value'], '.3g')}, "
                f"{r['runs']} runs, {self['wall_seconds']:.1f} s")
        return text + "".join(f"; warning: {w}" for w in self.get("warnings", []))

    @property
    def relative_error(self) -> float:
        """The rate's standard error over its value (inf when the rate is 0 or has no standard
        error, nan when it is unknown)."""
        r = self["rate"]
        if r["value"] is None:
            return float("nan")
        if not r["value"] or r["standard_error"] is None:
            return float("inf")
        return r["standard_error"] / r["value"]


_RARE = _core.defaults["rare_event"]  # the keywords' defaults: the library's


def rare_event_rate(model, sigma, *, score=_RARE["score"], replicas=_RARE["replicas"], kill=_RARE["kill"],
                    runs=_RARE["runs"], dt=None, steps_per_period=None, scheme=_RARE["scheme"], seed=_RARE["seed"],
                    threads=_RARE["threads"], start=_ESCAPE["start"], to=None, start_level=_RARE["start_level"],
                    burn_in=_RARE["burn_in"], first_run=_RARE["first_run"], max_iterations=_RARE["max_iterations"],
                    max_periods=_RARE["max_periods"], capture_radius=_ESCAPE["capture_radius"],
                    divergence_bound=_ESCAPE["divergence_bound"], progress=None):
    """The escape rate of the noisy model from one attractor to others by adaptive multilevel
    splitting (Cerou & Guyader 2007; TAMS, Lestang et al. 2018), as the escape_rate command.

    The chain is the phase-0 section map of `scheme` on its step grid (default ou-strang, 128
    steps per period, as run_ensemble): escapes are decided as run_ensemble decides them. A is the
    set where the quadratic quasipotential around the start orbit is below start_level sigma^2;
    the rate is the excursion rate from A (a direct run) times the probability p of reaching the
    destinations' capture balls before A (the splitting, `replicas` replicas, `kill` killed per
    iteration), with the reactive and return times' correction; its interval comes from `runs`
    independent runs. score: "distance" (default: Euclidean distance to the destination's section
    point) or "quasipotential" (the quadratic quasipotential around the start orbit); the mean
    does not depend on it, the variance does (README "Rare events": the quadratic one is far worse
    at small sigma, where its runs scatter over decades). start and to name attractors as in
    run_ensemble (to: a name or names; None: every other stable orbit).

    Returns a RareEventResult (escape_rate's JSON keys). Raises ValueError on bad arguments,
    KeyboardInterrupt on Ctrl-C (its .result holds the finished runs' summary).
    """
    dt, steps = _grid(dt, steps_per_period, _RARE["steps_per_period"])
    with progress_callback(progress, f"splitting sigma={sigma:g}", "run") as cb:
        try:
            return RareEventResult(_core.rare_event_rate(
                model, sigma, score=score, replicas=replicas, kill=kill, runs=runs, dt=dt, steps_per_period=steps,
                scheme=scheme, seed=seed, threads=threads, start=start, to=_names(to), start_level=start_level, burn_in=burn_in,
                first_run=first_run, max_iterations=max_iterations, max_periods=max_periods,
                capture_radius=capture_radius, divergence_bound=divergence_bound, progress=cb))
        except KeyboardInterrupt as e:
            if isinstance(getattr(e, "result", None), dict):
                e.result = RareEventResult(e.result)
            raise
