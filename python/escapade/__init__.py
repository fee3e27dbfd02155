"""escapade: noise-induced transitions in periodically forced nonlinear oscillators.

The compiled library lives in the private module ``escapade._core``; this package re-exports it,
with the long runs (run_ensemble, basins, frequency_response, simulate_sweep, trial_protocol,
replay_trial) wrapped for a progress bar and result objects with a summary repr.
``python -m escapade reproduce --out DIR`` makes the paper's simulation figures.
"""
from ._core import (  # noqa: F401
    Duffing,
    __version__,
    attractors,
    continued_orbits,
    escape_statistics,
    fit_analytic,
    fit_numerical,
    harmonic_balance_curve,
    harmonic_balance_folds,
    nayfeh_curve,
    nayfeh_folds,
    normals,
    periodic_orbits,
    read_sweep,
    shoot,
    quasipotential,
    quasipotential_curve,
    barrier_fit,
)
from ._api import (  # noqa: F401
    basins,
    frequency_response,
    replay_trial,
    run_ensemble,
    simulate_sweep,
    trial_protocol,
)
from ._results import (  # noqa: F401
    BasinsResult,
    EnsembleResult,
    FrequencyResponseResult,
    ProtocolResult,
    ReplayResult,
    Result,
    SweepResult,
)

OUTCOMES = ("escaped", "censored", "diverged")
