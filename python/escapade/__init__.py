"""escapade: noise-induced transitions in periodically forced nonlinear oscillators.

The compiled library lives in the private module ``escapade._core`` (typed in ``_core.pyi``);
this package re-exports it, with the long runs wrapped for a progress bar and result objects
(dicts with the keys of the records the commands write) with a summary repr; ``load`` reads any
output of the commands back as those results, and ``escapade.plot`` draws them.
``python -m escapade reproduce --out DIR`` makes the paper's simulation figures (the study is
``escapade.paper``) and ``python -m escapade plot FILE...`` the natural picture of any output.
Every keyword's default is the library's: ``defaults`` holds them by settings kind, ``F_N`` is the
frequency scale f = Omega F_N in Hz.
"""
from ._core import (  # noqa: F401
    F_N,
    PAPER_ANALYTIC_FIT,
    Duffing,
    DuffingArray2,
    DuffingArray3,
    DuffingBandpass,
    DuffingOU,
    Helmholtz,
    Polynomial1,
    Polynomial1W,
    Polynomial2,
    PythonModel1,
    PythonModel2,
    __version__,
    continued_orbits,
    defaults,
    fit_analytic,
    fit_numerical,
    harmonic_balance_curve,
    harmonic_balance_folds,
    landscape,
    model_from_dict,
    nayfeh_curve,
    nayfeh_folds,
    normals,
    periodic_orbits,
    read_sweep,
    shoot,
)
from ._api import (  # noqa: F401
    attractors,
    basins,
    continuation,
    frequency_response,
    quasipotential,
    quasipotential_curve,
    replay_trial,
    run_ensemble,
    simulate_sweep,
    trial_protocol,
)
from ._polynomial import polynomial  # noqa: F401
from ._python_model import SlowModelWarning, python_model, raises_model_errors as _raises_model_errors  # noqa: F401
from . import plot  # noqa: F401  (matplotlib is imported only when a function draws)
from ._load import load  # noqa: F401
from ._statistics import BarrierFitResult, barrier_fit, escape_statistics  # noqa: F401
from ._rare import RareEventResult, rare_event_rate  # noqa: F401

# Every function taking a model raises the error a Python model's function raised during it.
for _name in ("attractors", "basins", "continuation", "frequency_response", "quasipotential", "quasipotential_curve",
              "replay_trial", "run_ensemble", "landscape", "periodic_orbits", "shoot", "continued_orbits",
              "rare_event_rate"):
    globals()[_name] = _raises_model_errors(globals()[_name])
del _name
from ._results import (  # noqa: F401
    BasinsResult,
    EnsembleResult,
    FrequencyResponseResult,
    PathResult,
    ProtocolResult,
    QuasipotentialCurveResult,
    QuasipotentialResult,
    QuasipotentialRun,
    ReplayResult,
    Result,
    SweepResult,
    SysidResult,
)

OUTCOMES = ("escaped", "censored", "diverged")
MODELS = (Duffing, DuffingOU, DuffingBandpass, Helmholtz, DuffingArray2, DuffingArray3)
SCHEMES = ("euler-maruyama", "semi-implicit-euler-maruyama", "ou-strang", "baoab")
