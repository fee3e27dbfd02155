"""Result objects: dicts holding the records the commands write (the same keys as their JSON),
numeric arrays as numpy, with attribute access at every level (``r.statistics.escape_rate``), a
one-screen summary as their repr, and ``to_pandas()`` where a table is the natural form. They
pickle as the dicts they are."""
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


def model_omega(model: dict) -> float:
    """A record's model's Omega: a compiled model's key, or a run-time model's under 'parameters'."""
    return model["Omega"] if "Omega" in model else model["parameters"]["Omega"]


def model_state_names(model: dict) -> list:
    """A record's model's state components by name: a run-time model's own, else the class's."""
    if model.get("kind") == "polynomial":  # every record names its velocities
        return list(model["coordinates"]) + list(model["velocities"]) + list(model.get("auxiliary", []))
    from . import MODELS

    return next((list(c.state_names) for c in MODELS if c().kind == model.get("kind")), ["x", "v"])


def _hz(omega: float, f_n: float) -> str:
    return f"{omega:.5f} ({omega * f_n:.3f} Hz)"


def _wrap(value):
    """Nested dicts as Results, also inside lists (``fr.folds[0].Omega``)."""
    if isinstance(value, dict) and not isinstance(value, Result):
        return Result(value)
    if isinstance(value, list):
        return [_wrap(v) for v in value]
    return value


class Result(dict):
    """A dict of a run's record; ``r.key`` reads ``r["key"]``, nested dicts are Results too."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        for key, value in self.items():
            super().__setitem__(key, _wrap(value))

    def __setitem__(self, key, value):
        super().__setitem__(key, _wrap(value))

    def __getattr__(self, name):
        try:
            return self[name]
        except KeyError:
            raise AttributeError(name) from None

    def __dir__(self):
        return list(super().__dir__()) + [k for k in self if isinstance(k, str) and k.isidentifier()]

    def __reduce__(self):
        return (type(self), (dict(self),))

    def summary(self) -> str:
        """One or two lines on what the run found (the repr's first lines)."""
        return ""

    def __repr__(self) -> str:
        head = f"{type(self).__name__}(" + self.summary() + ")"
        keys = "\n".join(f"  {k}: {_describe(v)}" for k, v in self.items())
        return head + "\n" + keys


def _table(columns: dict):
    """A pandas DataFrame of a table's columns."""
    import pandas as pd

    return pd.DataFrame({k: np.asarray(v) for k, v in columns.items()})


def _quantile(q: dict) -> str:
    if not q["reached"]:
        return "not reached"
    upper = f"{q['upper']:.0f}" if q["upper"] is not None and math.isfinite(q["upper"]) else "beyond the horizon"
    return f"{q['value']:.0f} [95% CI {q['lower']:.0f}, {upper}]"


def _rate(r: dict) -> str:
    if r.get("undefined"):
        return "undefined: " + r["undefined"]
    return f"{r['rate_per_period']:.4g} per period [95% CI {r['lower']:.4g}, {r['upper']:.4g}]"


class EnsembleResult(Result):
    """Monte Carlo escape trials (run_ensemble), escape_mc's summary: 'settings' (model, sigma,
    scheme, dt_eff, seed, version, ...), 'problem' (the landscape's orbits, start, destinations and
    their capture balls), 'statistics' (counts, median_escape_period and quartiles with 95%
    intervals, escape_rate, the Kaplan-Meier and the paper's resampled survival), 'destinations'
    (per destination: escapes, share with its interval, rate, cumulative incidence),
    'interrupted', 'wall_seconds'; and escape_mc's CSV as 'trials' (trial, outcome, periods,
    destination and the section point's components)."""

    def summary(self) -> str:
        s, st = self["settings"], self["statistics"]
        text = (f"{s['model']['kind']} sigma={s['sigma']:g}, Omega={model_omega(s['model']):g}, start {s['start']}, "
                f"{s['trials']} trials x {s['periods']} periods, {s['scheme']} dt_eff={s['dt_eff']:.6g}, "
                f"seed {s['seed']}: escaped {st['escaped']}, censored {st['censored']}, diverged {st['diverged']}; "
                f"median escape period {_quantile(st['median_escape_period'])}; rate {_rate(st['escape_rate'])}")
        destinations = self.get("destinations") or []
        if len(destinations) > 1:
            text += "; first destination " + ", ".join(
                f"{d['name']} {d['escaped']}" + ("" if d["share"] is None else f" ({100 * d['share']:.0f}%)")
                for d in destinations)
        return text

    def to_pandas(self):
        """The per-trial table as a DataFrame (escape_mc's CSV)."""
        return _table(self["trials"])


class BasinsResult(Result):
    """Basins of attraction (basins), the basins command's JSON: labels[i, j] for the section
    point (x[j], v[i]); label k < len(attractors) is attractors[k], then 'diverged', then
    'undetermined' (see 'legend'); 'fractions' and 'counts' by name."""

    def summary(self) -> str:
        shares = ", ".join(f"{name} {100 * self['fractions'][name]:.1f}%" for name in self["legend"])
        nv, nx = self["labels"].shape
        return (f"{nx} x {nv} grid, x in [{self['x'][0]:g}, {self['x'][-1]:g}], v in [{self['v'][0]:g}, "
                f"{self['v'][-1]:g}], section phase {self['settings']['section_phase']:g}: {shares}")

    def to_xarray(self):
        """The label grid as an xarray DataArray over (v, x), the legend in its attributes."""
        import xarray as xr

        return xr.DataArray(self["labels"], coords={"v": self["v"], "x": self["x"]}, dims=("v", "x"), name="label",
                            attrs={"legend": list(self["legend"])})


class FrequencyResponseResult(Result):
    """The continued period-1 response (frequency_response, continuation), frequency_response's
    JSON: 'folds' and 'period_doublings' (each with its name, parameter value and orbit),
    'settings', 'complete'; the CSV's columns under 'curve' (the parameter, f_hz for Omega, the
    section point, amplitude, max_abs_x, multipliers, stability, floquet_type, branch)."""

    def summary(self) -> str:
        p, f_n = self["settings"]["parameter"], self["settings"]["f_n"]
        name = (lambda f: _hz(f[p], f_n)) if p == "Omega" else (lambda f: f"{f[p]:.6g}")
        folds = ", ".join(f"{f['name']} {name(f)}" for f in self["folds"]) or "no folds"
        values = self["curve"][p]
        return (f"{len(values)} points, {p} in [{values.min():.4g}, {values.max():.4g}]; folds: {folds}; "
                f"complete={self['complete']}")

    def to_pandas(self):
        """The curve's points as a DataFrame (frequency_response's CSV)."""
        return _table(self["curve"])


class QuasipotentialResult(Result):
    """One direction's barrier (quasipotential), as in the quasipotential command's JSON: 'barrier'
    (the lower of the methods'), 'shooting' and 'direct' with what each took, the orbits, the
    prefactor C of the rate C exp(-U / sigma^2) under 'prefactor' (with the action plot), and the
    paths (t, x, v, u, action) under 'paths'."""

    def summary(self) -> str:
        parts = [f"{m} {self[m]['barrier']:.6g}" for m in ("shooting", "direct") if m in self]
        text = f"{self['direction']} at Omega={self['Omega']:g}: U = {self['barrier']:.6g} ({', '.join(parts)})"
        if "prefactor" in self:
            text += f", C = {self['prefactor']['C']:.6g} per period"
        return text

    def rate(self, sigma):
        """The predicted rate per forcing period C exp(-U / sigma^2) at sigma (a number or an array);
        ValueError when the prefactor was not computed (method 'direct', or prefactor=False)."""
        if "prefactor" not in self:
            raise ValueError("no prefactor in this result: run quasipotential with method 'shooting' or 'both'")
        s = np.asarray(sigma, dtype=float)
        if np.any(~(s > 0)) or np.any(~np.isfinite(s)):
            raise ValueError("sigma must be positive and finite")
        return self["prefactor"]["C"] * np.exp(-self["barrier"] / s**2)

    def to_pandas(self, method: str = "direct"):
        """A method's path as a DataFrame (the command's PREFIX_path_<direction>_<method>.csv)."""
        return _table(self["paths"][method])


class QuasipotentialCurveResult(Result):
    """Both barriers across the bistable range (quasipotential_curve; the quasipotential command's
    'curve' and PREFIX_curve.csv). Keys: Omega (array), high_to_low and low_to_high (arrays of U,
    NaN where a frequency failed), jump_down and jump_up (the folds' Omega), method, seconds."""

    def summary(self) -> str:
        w = np.asarray(self["Omega"])
        if len(w) == 0:
            return "no frequencies"
        return f"{len(w)} frequencies, Omega in [{w.min():.5g}, {w.max():.5g}], method {self.get('method', '?')}"

    def to_pandas(self):
        """Omega, high_to_low, low_to_high as a DataFrame (the command's PREFIX_curve.csv)."""
        return _table({k: self[k] for k in ("Omega", "high_to_low", "low_to_high")})


class QuasipotentialRun(Result):
    """The quasipotential command's whole JSON read back (escapade.load): version, model, settings,
    high_to_low and/or low_to_high (each a QuasipotentialResult, as quasipotential() returns, with
    its paths read from their CSVs), and, when the command ran with --curve, 'curve' (a
    QuasipotentialCurveResult) and, with --mc-summary, 'monte_carlo_fit'."""

    def summary(self) -> str:
        parts = [f"{d} U = {self[d]['barrier']:.6g}" for d in ("high_to_low", "low_to_high") if d in self]
        return f"{self['model']['kind']} Omega={model_omega(self['model']):g}: " + ", ".join(parts)


class PathResult(Result):
    """One minimum-action path (the quasipotential command's PREFIX_path_<direction>_<method>.csv):
    version, model, direction, method, settings, and 'path' {t, x, v, u, action}."""

    def summary(self) -> str:
        p = self["path"]
        return (f"{self['direction']} by {self['method']}: {len(p['t'])} points, action "
                f"{p['action'][-1]:.6g} at the end")

    def to_pandas(self):
        return _table(self["path"])


class SysidResult(Result):
    """The sysid command's JSON: version, input (path, samples, f_n, a_p, columns and units),
    amplitude_scale, analytic and numerical (each fit: step, algorithm, values, std_errors, cost,
    rms, model, identified, ...), model (the fitted one, without Omega: what --model reads;
    Duffing(**r.model) builds it), physical (the model in the data's amplitude unit), identified,
    warnings, wall_seconds."""

    def summary(self) -> str:
        m = self["model"]
        return (f"fitted beta={m['beta']:.5g}, F={m['F']:.5g}, eta={m['eta']:.5g} from {self['input']['samples']} "
                f"samples; identified={self['identified']}")


class ReplayResult(Result):
    """One trial replayed alone (replay_trial): its outcome, its escape (or last) period and its
    section point after every period."""

    def summary(self) -> str:
        return f"trial {self['trial']}: {self['outcome']} at period {self['periods']}"


class SweepResult(Result):
    """A simulated quasi-static sweep down then up (simulate_sweep)."""

    def summary(self) -> str:
        return (f"{len(self['f_hz'])} samples, f in [{self['f_hz'].min():g}, {self['f_hz'].max():g}] Hz, "
                f"high-branch samples {int(np.sum(self['branch'] == 'high'))}")

    def to_pandas(self):
        return _table({k: self[k] for k in ("f_hz", "omega", "amplitude", "direction", "branch")})


class ProtocolResult(Result):
    """One simulated trial of the paper's experiment (trial_protocol)."""

    def summary(self) -> str:
        t = self["escape_time_s"]
        when = f"escape at {t:.1f} s ({self['escape_periods_after_noise']:.0f} periods after noise on)" \
            if t is not None else "no escape"
        return f"{len(self['t_s'])} samples to {self['t_s'][-1]:.0f} s; {when}"
