"""Result objects: plain dicts of numpy arrays and numbers (so ``r["periods"]`` and ``dict(r)``
work as before), with attribute access and a one-screen summary as their repr."""
from __future__ import annotations

import math

import numpy as np


def _describe(value) -> str:
    if isinstance(value, np.ndarray):
        return f"array{value.shape} {value.dtype}"
    if isinstance(value, dict):
        return "{" + ", ".join(value) + "}"
    if isinstance(value, list):
        return f"list[{len(value)}]"
    if isinstance(value, float):
        return f"{value:.6g}"
    return repr(value)


def _hz(omega: float, f_n: float) -> str:
    return f"{omega:.5f} ({omega * f_n:.3f} Hz)"


class Result(dict):
    """A dict of a run's arrays and numbers; ``r.key`` reads ``r["key"]``."""

    def __getattr__(self, name):
        try:
            return self[name]
        except KeyError:
            raise AttributeError(name) from None

    def summary(self) -> str:
        """One or two lines on what the run found (the repr's first lines)."""
        return ""

    def __repr__(self) -> str:
        head = f"{type(self).__name__}(" + self.summary() + ")"
        keys = "\n".join(f"  {k}: {_describe(v)}" for k, v in self.items())
        return head + "\n" + keys


def _quantile(q: dict) -> str:
    if not q["reached"]:
        return "not reached"
    upper = f"{q['upper']:.0f}" if math.isfinite(q["upper"]) else "beyond the horizon"
    return f"{q['value']:.0f} [95% CI {q['lower']:.0f}, {upper}]"


class EnsembleResult(Result):
    """Monte Carlo escape trials (run_ensemble): per-trial arrays trial, outcome (0 escaped,
    1 censored, 2 diverged), periods, x, v; the attractors ('problem'), every setting
    ('settings') and escape_mc's statistics ('statistics')."""

    def summary(self) -> str:
        s, st = self["settings"], self["statistics"]
        r = st["rate"]
        return (f"sigma={s['sigma']:g}, Omega={s['model']['Omega']:g}, start {s['start']}, {s['trials']} trials x "
                f"{s['periods']} periods, dt_eff={s['dt_eff']:.6g}, seed {s['seed']}: escaped {st['escaped']}, "
                f"censored {st['censored']}, diverged {st['diverged']}; median escape period {_quantile(st['median'])}; "
                f"rate {r['rate']:.4g} per period [95% CI {r['lower']:.4g}, {r['upper']:.4g}]")


class BasinsResult(Result):
    """Basins of attraction (basins): labels[i, j] for the section point (x[j], v[i]); label k <
    len(attractors) is attractors[k], then 'diverged', then 'undetermined' (see 'legend')."""

    def summary(self) -> str:
        shares = ", ".join(f"{name} {100 * f:.1f}%" for name, f in zip(self["legend"], self["fractions"]))
        nv, nx = self["labels"].shape
        return (f"{nx} x {nv} grid, x in [{self['x'][0]:g}, {self['x'][-1]:g}], v in [{self['v'][0]:g}, "
                f"{self['v'][-1]:g}], section phase {self['section_phase']:g}: {shares}")


class FrequencyResponseResult(Result):
    """The continued period-1 frequency response (frequency_response): arrays along the curve
    (omega, f_hz, x0, v0, amplitude, max_abs_x, multipliers), per-point stability and branch, the
    folds and period doublings."""

    def summary(self) -> str:
        folds = ", ".join(f"{f['name']} {_hz(f['omega'], self['f_n'])}" for f in self["folds"]) or "no folds"
        return (f"{len(self['omega'])} points, Omega in [{self['omega'].min():.4g}, {self['omega'].max():.4g}]; "
                f"folds: {folds}; complete={self['complete']}")


class ReplayResult(Result):
    """One trial replayed alone (replay_trial): its outcome, its escape (or last) period and its
    section point after every period."""

    def summary(self) -> str:
        return f"{self['outcome']} at period {self['periods']}"


class SweepResult(Result):
    """A simulated quasi-static sweep down then up (simulate_sweep)."""

    def summary(self) -> str:
        return (f"{len(self['f_hz'])} samples, f in [{self['f_hz'].min():g}, {self['f_hz'].max():g}] Hz, "
                f"high-branch samples {sum(b == 'high' for b in self['branch'])}")


class ProtocolResult(Result):
    """One simulated trial of the paper's experiment (trial_protocol)."""

    def summary(self) -> str:
        t = self["escape_time_s"]
        when = f"escape at {t:.1f} s ({self['escape_periods_after_noise']:.0f} periods after noise on)" \
            if math.isfinite(t) else "no escape"
        return f"{len(self['t_s'])} samples to {self['t_s'][-1]:.0f} s; {when}"
