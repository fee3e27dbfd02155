"""escape_statistics and barrier_fit from Python values, checked first: a list of the wrong kind is a
ValueError that says what is wrong (not the binding's TypeError), and a barrier fit whose window
cannot hold the Arrhenius asymptotics warns and says so in its result."""
from __future__ import annotations

import numbers
import warnings

import numpy as np

from . import _core
from ._results import Result

OUTCOMES = ("escaped", "censored", "diverged")


def _sequence(values, name: str) -> list:
    if values is None or isinstance(values, (str, bytes, dict)) or not hasattr(values, "__len__"):
        raise ValueError(f"{name} must be a list or array, not {type(values).__name__}")
    return list(values)


def _numbers(values, name: str) -> list:
    out = _sequence(values, name)
    for i, v in enumerate(out):
        if isinstance(v, bool) or not isinstance(v, numbers.Real) or not np.isfinite(float(v)):
            raise ValueError(f"{name}[{i}] must be a finite number, not {v!r:.40}")
    return [float(v) for v in out]


def escape_statistics(outcome, periods, **options):
    """escape_mc's statistics of trials given as outcomes ('escaped', 'censored', 'diverged') and
    periods (whole numbers >= 0), one of each per trial; the keywords are _core.escape_statistics'
    (tail_start, slowest_multiplier, horizon, confidence, bin_size, draws, seed). ValueError on
    empty, unequal or malformed lists."""
    outcome = _sequence(outcome, "outcome")
    periods = _sequence(periods, "periods")
    if not outcome:
        raise ValueError("escape statistics need at least one trial (outcome and periods are empty)")
    if len(outcome) != len(periods):
        raise ValueError(f"outcome and periods must have the same length ({len(outcome)} and {len(periods)})")
    for i, o in enumerate(outcome):
        if not isinstance(o, str) or o not in OUTCOMES:
            raise ValueError(f"outcome[{i}]: an outcome is 'escaped', 'censored' or 'diverged', not {o!r:.40}")
    whole = []
    for i, p in enumerate(periods):
        if isinstance(p, bool) or not isinstance(p, numbers.Real) or not float(p).is_integer() or p < 0 or p >= 2**62:
            raise ValueError(f"periods[{i}] must be a whole number of periods >= 0, not {p!r:.40}")
        whole.append(int(p))
    return _core.escape_statistics(outcome, np.asarray(whole, dtype=np.int64), **options)


class BarrierFitResult(Result):
    """barrier_fit's result: U ('barrier') with its interval ('lower', 'upper', 'standard_error',
    'confidence'), log C ('log_prefactor'), 'chi_square' on 'dof', the 'sigma_window', U/sigma^2 over
    it ('difficulty_window') and a 'warning' (None when the window is fine)."""

    def summary(self) -> str:
        lo, hi = self["sigma_window"]
        d = self["difficulty_window"]
        text = (f"U = {self['barrier']:.4g} [{100 * self['confidence']:.0f}% CI {self['lower']:.4g}, {self['upper']:.4g}], "
                f"log C = {self['log_prefactor']:.4g}, chi2 {self['chi_square']:.3g} on {self['dof']} dof, "
                f"sigma in [{lo:g}, {hi:g}] (U/sigma^2 {d[0]:.3g} to {d[1]:.3g})")
        return text + (f"; warning: {self['warning']}" if self.get("warning") else "")


def barrier_fit(sigma, rate, *, rate_low=None, rate_high=None, events=None, confidence=0.95) -> BarrierFitResult:
    """The barrier U from escape rates: the weighted least-squares line log lambda = log C - U / sigma^2
    (the quasipotential command's 'monte_carlo_fit'). Weights from the events behind each rate (se of
    log lambda = 1 / sqrt(events)) or from the rates' confidence intervals (rate_low, rate_high).
    Warns (UserWarning) when U/sigma^2 falls below 3 in the window, where the prefactor's own
    sigma-dependence biases the slope. ValueError on bad input."""
    sigma, rate = _numbers(sigma, "sigma"), _numbers(rate, "rate")
    given = {k: None if v is None else _numbers(v, k) for k, v in
             (("rate_low", rate_low), ("rate_high", rate_high), ("events", events))}
    fit = BarrierFitResult(_core.barrier_fit(sigma, rate, confidence=float(confidence), **given))
    if fit.get("warning"):
        warnings.warn(fit["warning"], UserWarning, stacklevel=2)
    return fit
