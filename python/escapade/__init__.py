"""escapade: noise-induced transitions in periodically forced nonlinear oscillators.

The compiled library lives in the private module ``escapade._core``; this package re-exports it.
"""
from ._core import (  # noqa: F401
    Duffing,
    __version__,
    attractors,
    normals,
    periodic_orbits,
    replay_trial,
    run_ensemble,
    frequency_response,
    continued_orbits,
    basins,
    read_sweep,
    fit_analytic,
    fit_numerical,
    simulate_sweep,
    trial_protocol,
    nayfeh_curve,
    nayfeh_folds,
    harmonic_balance_curve,
    harmonic_balance_folds,
    shoot,
    quasipotential,
    quasipotential_curve,
    barrier_fit,
)

OUTCOMES = ("escaped", "censored", "diverged")
