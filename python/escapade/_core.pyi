"""Types of escapade's compiled module. Every function taking a model accepts any of the model
classes (one overload per model). Results are dicts with the keys of the records the commands
write; numeric arrays are numpy arrays, JSON null is None (an undefined or unbounded number)."""
from typing import Any, Callable, Dict, List, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

__version__: str

Record = Dict[str, Any]
Progress = Optional[Callable[[int, int], None]]

class _Model:
    kind: str
    dim: int
    state_names: List[str]
    parameters: List[str]
    eta: float
    alpha: float
    beta: float
    F: float
    Omega: float
    gamma: float
    delta: float
    @property
    def period(self) -> float: ...
    def to_dict(self) -> Dict[str, Union[str, float]]:
        """{'kind': ..., every parameter}: the 'model' object of every output."""
    def replace(self, **parameters: float) -> "_Model": ...

class Duffing(_Model):
    """x'' + (eta + delta x^2) x' + alpha x + beta x^3 + gamma x^5 = F cos(Omega t) + sigma xi(t).
    State (x, v). Defaults: the paper's eta = 0.009, alpha = 1, beta = -0.48, F = 0.007, Omega = 0.9."""
    def __init__(self, **parameters: float) -> None: ...

class DuffingOU(_Model):
    """Duffing driven by an Ornstein-Uhlenbeck force z of correlation time tau_c (state x, v, z)."""
    tau_c: float
    def __init__(self, **parameters: float) -> None: ...

class DuffingBandpass(_Model):
    """Duffing driven by a band-pass filtered force (centre omega_c, bandwidth b; state x, v, q, w)."""
    omega_c: float
    bandwidth: float
    def __init__(self, **parameters: float) -> None: ...

Model = Union[Duffing, DuffingOU, DuffingBandpass]

def model_from_dict(record: Record) -> Model:
    """The model of a record: its parameters with 'kind', or any output holding them under 'model'
    or 'settings.model'."""

# --- Monte Carlo ---------------------------------------------------------------------------------

def run_ensemble(model: Model, sigma: float, *, trials: int = 200, periods: int = 5000, dt: float = 0.0,
                 steps_per_period: int = 128, scheme: str = "ou-strang", seed: int = 1, threads: int = 0, start: str = "high",
                 capture_radius: float = 0.0, divergence_bound: float = 10.0, first_trial: int = 0,
                 tail_start: float = -1.0, progress: Progress = None) -> Record:
    """escape_mc's summary: settings {version, model, period, sigma, scheme, dt_requested, dt_eff,
    steps_per_period, periods, trials, first_trial, seed, rng, start, tail_start}, problem {start,
    attractors {high, low, saddle}, escape_criterion {rule, destination, capture_center,
    capture_radius, capture_check, divergence_bound}}, statistics {trials, escaped, censored,
    diverged, median_escape_period, lower_quartile, upper_quartile (each {probability, reached,
    value, lower, upper}), escape_rate {rate_per_period, lower, upper, confidence, tail_start,
    events, exposure[, undefined]}, survival_kaplan_meier {time, survival, std_error, at_risk,
    events}, survival_resampled {time, mean, std_dev, bin_size, draws}}, interrupted,
    wall_seconds; and trials {trial, outcome, periods, <state names>} (escape_mc's CSV)."""

def replay_trial(model: Model, sigma: float, trial: int, *, periods: int = 5000, dt: float = 0.0,
                 steps_per_period: int = 128, scheme: str = "ou-strang", seed: int = 1, start: str = "high", capture_radius: float = 0.0,
                 divergence_bound: float = 10.0) -> Record:
    """{trial, outcome, periods, section_points (periods x dim), state_names}."""

def attractors(model: Model, *, start: str = "high", capture_radius: float = 0.0,
               divergence_bound: float = 10.0) -> Record:
    """escape_mc's 'problem': {start, attractors {high, low, saddle}, escape_criterion}."""

def escape_statistics(outcome: Sequence[str], periods: npt.ArrayLike, *, tail_start: float = -1.0,
                      slowest_multiplier: float = 0.0, horizon: int = 0, confidence: float = 0.95,
                      bin_size: int = 50, draws: int = 10, seed: int = 0) -> Record:
    """escape_mc's 'statistics' of the given trials."""

def normals(seed: int, trial: int, steps_per_period: int, first_step: int, count: int) -> npt.NDArray[np.float64]:
    """The standard normals a trial draws, by draw index on a grid of steps_per_period per period."""

# --- periodic orbits and continuation ------------------------------------------------------------
# An orbit: {section_point, monodromy, stability, floquet_type, floquet_multipliers (dim x 2: real,
# imaginary), first_harmonic_amplitude, max_abs_x, residual}.

def periodic_orbits(model: Model, *, steps_per_period: int = 2048) -> List[Record]: ...
def shoot(model: Model, guess: Sequence[float], *, steps_per_period: int = 2048) -> Optional[Record]: ...
def continued_orbits(model: Model) -> List[Record]: ...
def frequency_response(model: Model, *, omega_min: float = 0.75, omega_max: float = 1.05, f_n: float = 20.0,
                       max_step: float = 0.02, steps_per_period: int = 1024) -> Record:
    """frequency_response's JSON {version, model, method, settings, points, complete,
    period_map_evaluations, folds, period_doublings[, bistable_range]} and its CSV's columns under
    'curve' {Omega, f_hz, <state>0, amplitude, max_abs_x, mu<k>_re, mu<k>_im, stability,
    floquet_type, branch}."""
def continuation(model: Model, parameter: str, lower: float, upper: float, *, max_step: float = 0.02,
                 steps_per_period: int = 1024) -> Record:
    """As frequency_response, in any continuable parameter."""
def nayfeh_curve(beta: float, F0: float, eta: float, *, points: int = 2000) -> Record:
    """{amplitude, omega, sign}."""
def nayfeh_folds(beta: float, F0: float, eta: float) -> Record:
    """{omega, amplitude}."""
def harmonic_balance_curve(model: Duffing, *, points: int = 2000) -> Record: ...
def harmonic_balance_folds(model: Duffing, *, omega_min: float = 0.3, omega_max: float = 2.0) -> Record: ...

# --- basins --------------------------------------------------------------------------------------

def basins(model: Model, *, nx: int = 401, nv: int = 401, x_min: float = -1.5, x_max: float = 1.5,
           v_min: float = -1.5, v_max: float = 1.5, phase: float = 0.0, max_periods: int = 3000,
           steps_per_period: int = 128, divergence_bound: float = 10.0, threads: int = 0,
           progress: Progress = None) -> Record:
    """The basins command's JSON {version, model, settings, labels, axes, attractors,
    period_one_orbits, legend, fractions, counts, undetermined, interrupted, seconds} with labels
    (nv x nx uint8), x and v."""

# --- system identification -----------------------------------------------------------------------

def read_sweep(path: str, *, f_n: float = 20.0, a_p: float = 0.0, frequency_column: str = "",
               frequency_unit: str = "", amplitude_column: str = "", amplitude_unit: str = "",
               branch_column: str = "", direction_column: str = "", order_column: str = "") -> Record:
    """{omega, amplitude, sign, a_p, f_n, branches_from_direction, frequency_column, frequency_unit,
    amplitude_column, amplitude_unit, amplitude_scale}. Empty column names: f_hz | omega, amplitude,
    branch, direction, order; frequency_unit hz, omega or rad/s (empty: from the column's name)."""
def fit_analytic(omega: Sequence[float], amplitude: Sequence[float], sign: Sequence[int]) -> Record:
    """{step, algorithm, values, std_errors (None: not identified), cost, rms, evaluations, stop_reason,
    model, identified, not_identified, identification, condition_number, residual_at_precision[, note]}."""
def fit_numerical(omega: Sequence[float], amplitude: Sequence[float], sign: Sequence[int], start: Duffing) -> Record:
    """As fit_analytic, with starts [{start, rms}] and best_start."""
def simulate_sweep(model: Duffing, *, f_high_hz: float = 20.0, f_low_hz: float = 15.0, frequencies: int = 51,
                   f_n: float = 20.0, sigma: float = 0.0, measurement_noise: float = 0.0, seed: int = 1,
                   csv_path: str = "") -> Record:
    """{f_hz, omega, amplitude, direction, branch}."""
def trial_protocol(model: Duffing, *, sigma: float = 0.0045, seed: int = 1, trial: int = 0, dt: float = 1e-3) -> Record:
    """{t_s, x, f_hz, sigma, envelope_t_s, envelope, escape_time_s, escape_periods_after_noise,
    high_amplitude, low_amplitude, threshold}."""

# --- quasipotential ------------------------------------------------------------------------------

def quasipotential(model: Model, direction: str = "high_to_low", *, method: str = "both",
                   steps_per_period: int = 128, launch_level: float = 1e-8, grid: int = 256,
                   progress: Progress = None) -> Record:
    """The quasipotential command's record of one direction {direction, Omega, barrier, start,
    destination, saddle, shooting, direct, relative_difference}, its settings, and paths
    {shooting, direct} each {t, x, v, u, action}."""
def quasipotential_curve(model: Model, *, count: int = 20, method: str = "direct",
                         progress: Progress = None) -> Record:
    """{Omega, high_to_low, low_to_high, jump_down, jump_up, method, seconds}."""
def barrier_fit(sigma: Sequence[float], rate: Sequence[float], *, rate_low: Optional[Sequence[float]] = None,
                rate_high: Optional[Sequence[float]] = None, events: Optional[Sequence[float]] = None,
                confidence: float = 0.95) -> Record:
    """{barrier, lower, upper, standard_error, confidence, log_prefactor, chi_square, dof,
    sigma_window, fit}."""

# --- rare events (adaptive multilevel splitting) ---------------------------------------------------

def rare_event_rate(model: Model, sigma: float, *, score: str = "distance", replicas: int = 200, kill: int = 10,
                    runs: int = 10, dt: float = 0.0, steps_per_period: int = 128, scheme: str = "ou-strang",
                    seed: int = 1, threads: int = 0, start: str = "high", start_level: float = 1.0, burn_in: int = -1,
                    first_run: int = 0, max_iterations: int = 10000000, max_periods: int = 10000000,
                    capture_radius: float = 0.0, divergence_bound: float = 10.0, progress: Progress = None) -> Record:
    """escape_rate's summary: settings {version, method, model, period, sigma, scheme, dt_requested,
    steps_per_period_requested, dt_eff, steps_per_period, seed, rng, start, score, start_level,
    replicas, kill, runs, first_run, burn_in, max_iterations, max_steps}, problem, start_set {rule,
    covariance, covariance_source, saddle_quasipotential}, rate {rate_per_period, value,
    standard_error, lower, upper, confidence, runs}, probability, excursion_rate (each {value,
    standard_error, lower, upper, confidence, runs}), iterations, trajectories, steps,
    steps_integrated, runs (the finished ones, by run: run, rate_per_period, probability,
    excursion_rate, exits, exposure_periods, direct_returned, direct_reactive, fail_periods,
    reactive_periods, iterations, trajectories, steps, reached, extinct, cancelled), interrupted,
    wall_seconds."""
