"""The long runs, over the compiled ones: a progress bar, and result objects with a summary repr.
The C++ side releases the GIL and polls for Ctrl-C, which raises KeyboardInterrupt."""
from __future__ import annotations

from . import _core
from ._progress import progress_callback
from ._results import (BasinsResult, EnsembleResult, FrequencyResponseResult, ProtocolResult, ReplayResult,
                       SweepResult)


def run_ensemble(model, sigma, trials=200, periods=5000, dt=1e-4, seed=1, threads=0, start="high",
                 capture_radius=0.0, first_trial=0, tail_start=-1.0, progress=None):
    """Monte Carlo escape trials of the noisy model from one attractor to the other, as escape_mc.

    Explicit Euler-Maruyama with dt_eff = T / round(T / dt), Philox noise keyed by (seed, trial):
    trial i gives the same result on any thread count. A trial has escaped at the first phase-0
    section point inside the destination attractor's capture ball (capture_radius 0: the largest
    safe one), diverged past |x| = 10, and is censored at the horizon `periods`.

    Parameters: model (Duffing), sigma (noise intensity), trials, periods (horizon in forcing
    periods), dt, seed, threads (0: all), start ('high' or 'low'), capture_radius, first_trial
    (the first trial's index), tail_start (period the escape rate's exponential tail starts at;
    -1: three relaxation times of the start attractor, as escape_mc), progress (None: a bar when
    stderr is a terminal; True/False; or a callable progress(done, total) in trial-periods).

    Returns an EnsembleResult: arrays trial (uint32), outcome (uint8: 0 escaped, 1 censored,
    2 diverged), periods (int64), x, v (the section point at the end); 'problem' (attractors,
    capture ball), 'settings' (every parameter, seed, scheme, version) and 'statistics' (counts,
    median and quartiles with 95% intervals, rate per period with its 95% interval, Kaplan-Meier
    survival, the paper's resampled P_H(t)). Raises ValueError on bad arguments or an Omega
    without bistability, KeyboardInterrupt on Ctrl-C.
    """
    with progress_callback(progress, f"sigma={sigma:g}", "trial-period") as cb:
        return EnsembleResult(_core.run_ensemble(model, sigma, trials, periods, dt, seed, threads, start,
                                                 capture_radius, first_trial, tail_start, cb))


def replay_trial(model, sigma, trial, periods=5000, dt=1e-4, seed=1, start="high", capture_radius=0.0):
    """Trial `trial` of run_ensemble(model, sigma, ..., seed) alone, bit for bit, with its section
    point after every period: a ReplayResult with outcome ('escaped', 'censored', 'diverged'),
    periods (the escape or last period) and section_points (periods x 2)."""
    return ReplayResult(_core.replay_trial(model, sigma, trial, periods, dt, seed, start, capture_radius))


def basins(model, nx=401, nv=401, x_min=-1.5, x_max=1.5, v_min=-1.5, v_max=1.5, phase=0.0, max_periods=3000,
           steps_per_period=128, threads=0, progress=None):
    """Basins of attraction of the noise-free model on the Poincare section at `phase`.

    Every point of an nx x nv grid over [x_min, x_max] x [v_min, v_max] is followed (RK4, whole
    periods) until it enters a stable period-1 orbit's safe capture ball, runs past |x| = 10, or
    reaches max_periods (undetermined). progress: as run_ensemble's, counted in grid points.

    Returns a BasinsResult: labels (nv x nx uint8, labels[i, j] for (x[j], v[i])), axes x and v,
    attractors (name, section_point, capture_radius), legend (the label names: the attractors,
    'diverged', 'undetermined'), fractions per label, section_phase, seconds.
    """
    with progress_callback(progress, f"basins Omega={model.Omega:g}", "point") as cb:
        return BasinsResult(_core.basins(model, nx, nv, x_min, x_max, v_min, v_max, phase, max_periods,
                                         steps_per_period, threads, cb))


def frequency_response(model, omega_min=0.75, omega_max=1.05, f_n=20.0, max_step=0.02, steps_per_period=1024):
    """The period-1 frequency response by pseudo-arclength continuation in Omega through both folds.

    Returns a FrequencyResponseResult: along the curve omega, f_hz, x0, v0 (the phase-0 section
    point), amplitude (first harmonic), max_abs_x, multipliers (n x 2 complex), stability and
    branch per point; folds and period_doublings (each with name, omega, f_hz and the orbit);
    f_n; complete (False when the curve left the range before both folds).
    """
    return FrequencyResponseResult(_core.frequency_response(model, omega_min, omega_max, f_n, max_step,
                                                            steps_per_period))


def simulate_sweep(model, f_high_hz=20.0, f_low_hz=15.0, frequencies=51, f_n=20.0, sigma=0.0,
                   measurement_noise=0.0, seed=1, csv_path=""):
    """A quasi-static frequency sweep of the model, down from f_high_hz to f_low_hz and back up, as
    the paper's experiment: a SweepResult with f_hz, omega, amplitude (first harmonic), direction and
    the true branch of every sample; with csv_path, also written in the sysid command's format."""
    return SweepResult(_core.simulate_sweep(model, f_high_hz, f_low_hz, frequencies, f_n, sigma, measurement_noise,
                                            seed, csv_path))


def trial_protocol(model, sigma=0.0045, seed=1, trial=0, dt=1e-3):
    """One trial of the paper's experiment on the model: ramp 20 -> 18 Hz over 40 s, hold, noise on
    at 70 s, end at 225 s (f_n = 20 Hz). A ProtocolResult with the decimated time series (t_s, x,
    f_hz, sigma), the first-harmonic envelope per period, and the escape seen from it."""
    return ProtocolResult(_core.trial_protocol(model, sigma, seed, trial, dt))
