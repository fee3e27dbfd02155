"""Models from a Python function: the accelerations a(q, v, theta; parameters), for models that are
not polynomial (``escapade.polynomial`` runs those at compiled speed).

``python_model`` compiles the function with numba where it is installed (a C function the library
calls from its own threads, no interpreter in the loop) and otherwise calls it in the interpreter
through ctypes, which is slow (the documentation's how-to states both costs); the slow path is
announced with a ``SlowModelWarning``. Either way the model is a class of ``escapade._core`` that
every function takes, and its record names the function, its source and the path that ran it.
"""
from __future__ import annotations

import ctypes
import functools
import inspect
import math
import warnings

import numpy as np

from . import _core


class SlowModelWarning(UserWarning):
    """A model's function runs in the Python interpreter: correct, but slow (pip install numba)."""


_SIGNATURE = ctypes.CFUNCTYPE(None, ctypes.POINTER(ctypes.c_double), ctypes.c_double,
                              ctypes.POINTER(ctypes.c_double), ctypes.POINTER(ctypes.c_double))


class FunctionOwner:
    """What keeps a model's function alive: the function, its compiled or ctypes callable, and the
    first exception the interpreted function raised in a run (raised again when the run returns)."""

    def __init__(self, function, jit):
        self.function = function
        self.jit = jit
        self.callable = None
        self.error = None


def _argument_sources(function, states, parameters):
    """For each argument of the function the model passes (by name: one with a default that names
    nothing keeps its default): ("y", i, name), ("theta", 0, name) or ("p", j, name)."""
    try:
        signature = inspect.signature(getattr(function, "py_func", function))
    except (TypeError, ValueError) as e:
        raise ValueError(f"the acceleration function's arguments cannot be read: {e}") from None
    sources = []
    for name, arg in signature.parameters.items():
        if arg.kind in (arg.VAR_POSITIONAL, arg.VAR_KEYWORD):
            raise ValueError("the acceleration function names each argument it reads (no *args or **kwargs)")
        if arg.kind == arg.POSITIONAL_ONLY:
            raise ValueError(f"the acceleration function's argument {name!r} is positional-only; each is passed by name")
        if name in states:
            sources.append(("y", states.index(name), name))
        elif name == "theta":
            sources.append(("theta", 0, name))
        elif name in parameters:
            sources.append(("p", parameters.index(name), name))
        elif arg.default is not arg.empty:
            continue
        else:
            raise ValueError(f"the acceleration function's argument {name!r} is neither a state ("
                             f"{', '.join(states)}), theta nor a parameter ({', '.join(parameters)})")
    return sources


def _arguments(sources, y, theta, p):
    """The keyword arguments of one call: each source's state, theta or parameter."""
    return {name: y[i] if kind == "y" else theta if kind == "theta" else p[i] for kind, i, name in sources}


def _numba_callable(function, sources, dim, dof, npar):
    """A numba cfunc calling the function: (its address, the cfunc)."""
    import numba
    from numba import types

    user = function if hasattr(function, "py_func") else numba.njit(function)
    args = ", ".join("%s=%s" % (s[2], "y[%d]" % s[1] if s[0] == "y" else "theta" if s[0] == "theta" else "p[%d]" % s[1])
                     for s in sources)
    body = [f"def _call(y_ptr, theta, p_ptr, out_ptr):",
            f"    y = carray(y_ptr, ({dim},))",
            f"    p = carray(p_ptr, ({max(npar, 1)},))",
            f"    out = carray(out_ptr, ({dof},))"]
    # NaN first: a numba function that raises returns from the cfunc without writing its result.
    body += [f"    out[{i}] = nan" for i in range(dof)] + [f"    r = user({args})"]
    body += ["    out[0] = r"] if dof == 1 else [f"    out[{i}] = r[{i}]" for i in range(dof)]
    namespace = {"carray": numba.carray, "user": user, "nan": math.nan}
    exec("\n".join(body), namespace)  # noqa: S102 (the text is ours: indices into the state and parameters)
    signature = types.void(types.CPointer(types.float64), types.float64, types.CPointer(types.float64),
                           types.CPointer(types.float64))
    compiled = numba.cfunc(signature, cache=False)(namespace["_call"])
    return compiled.address, compiled


def _interpreted_callable(owner, sources, dof):
    """A ctypes callback calling the function in the interpreter; an exception is kept on the owner
    and the accelerations are NaN (the run stops the trial, and the wrapper raises it)."""
    function = owner.function
    dim = 2 * dof

    def call(y, theta, p, out):
        try:
            if not all(math.isfinite(y[i]) for i in range(dim)):
                raise OverflowError  # a run-away trajectory: NaN, the engine's divergence, no error of the model's
            r = function(**_arguments(sources, y, theta, p))
            if dof == 1:
                out[0] = float(r)
            else:
                for i in range(dof):
                    out[i] = float(r[i])
        except OverflowError:  # as numba's float arithmetic gives inf: the trajectory ran away
            for i in range(dof):
                out[i] = math.nan
        except BaseException as e:  # noqa: BLE001 (a callback must not let anything through to C)
            if owner.error is None:
                owner.error = e
            for i in range(dof):
                out[i] = math.nan

    callback = _SIGNATURE(call)
    return ctypes.cast(callback, ctypes.c_void_p).value, callback


def _source(function):
    try:
        return inspect.getsource(getattr(function, "py_func", function))
    except (OSError, TypeError):
        return None


def python_model(acceleration, *, parameters, coordinates=("x",), velocities=None, noise=None, help=None,
                 guesses=None, response_range=None, jit=None, **record):
    """A model from its accelerations, a Python function of the states, theta = Omega t and the
    parameters, each argument named as one of them (in any order, any subset)::

        def beam(x, v, theta, eta, alpha, beta, F):
            return F * np.cos(theta) - eta * v - alpha * x - beta * x**3

        model = escapade.python_model(beam, parameters=dict(eta=0.009, alpha=1, beta=-0.48, F=0.007, Omega=0.9))

    One coordinate returns a number, two a pair. ``parameters`` holds Omega (the forcing
    frequency) and every parameter the function reads; ``noise`` is the velocities' noise (a
    number, or a dof x dof matrix G: sigma G dW), default the identity. ``guesses`` (phase-0
    states) and ``response_range`` (an Omega range holding the response's folds) replace the ones
    found from the rest states of the phase-averaged system.

    ``jit``: None compiles with numba when it is installed and the function compiles, else runs it
    in the interpreter with a SlowModelWarning; True requires numba; False always interprets.
    A record's model rebuilds with ``python_model(function, **record["model"])``.
    """
    if jit in ("numba", "python"):  # a record's value (python_model(f, **record["model"])): numba where it can
        jit = None if jit == "numba" else False
    elif jit is not None and not isinstance(jit, bool):
        raise ValueError(f"jit is None, True or False (or a record's 'numba' or 'python'), not {jit!r}")
    if not callable(acceleration):
        raise TypeError("the acceleration is a function a(states..., theta, parameters...)")
    coordinates = list(coordinates if not isinstance(coordinates, str) else [coordinates])
    if not coordinates or len(coordinates) > 2:
        raise ValueError(f"escapade runs Python models of 1 or 2 coordinates; this one has {len(coordinates)}")
    dof = len(coordinates)
    if velocities is None:
        velocities = ["v" if q == "x" else "v" + q[1:] if q[:1] == "x" and q[1:].isdigit() else q + "_dot"
                      for q in coordinates]
    velocities = list(velocities)
    states = coordinates + velocities
    if len(velocities) != dof or len(set(states)) != len(states) or "theta" in states:
        raise ValueError(f"one velocity per coordinate, every state name distinct and not theta: {states}")
    if not isinstance(parameters, dict):
        raise TypeError("parameters is a dict of name -> value, Omega among them")
    names = list(parameters)
    if "Omega" not in names:
        raise ValueError("the parameters need Omega, the forcing frequency")
    values = []
    for name in names:
        value = parameters[name]
        if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)) or \
                not math.isfinite(float(value)):
            raise ValueError(f"parameter {name!r} must be a finite number, not {value!r}")
        if name in states or name == "theta":
            raise ValueError(f"parameter {name!r} has the name of a state or of theta")
        values.append(float(value))
    help = dict(help or {})
    unknown = set(help) - set(names)
    if unknown:
        raise ValueError(f"help for {', '.join(sorted(unknown))}, which is not a parameter")
    if noise is None:
        noise = np.eye(dof)
    noise = np.asarray(noise, dtype=float)
    if noise.ndim == 0:
        noise = float(noise) * np.eye(dof)
    if noise.shape != (dof, dof) or not np.all(np.isfinite(noise)):
        raise ValueError(f"the noise is a finite number or a {dof} x {dof} matrix, not one of shape {noise.shape}")
    guesses = [] if guesses is None else [list(map(float, g)) for g in guesses]
    if any(len(g) != 2 * dof or not all(map(math.isfinite, g)) for g in guesses):
        raise ValueError(f"each guess is a finite state of {2 * dof} components ({', '.join(states)})")
    if response_range is not None:
        response_range = [float(r) for r in response_range]
        if len(response_range) != 2 or not 0 < response_range[0] < response_range[1] or \
                not math.isfinite(response_range[1]):
            raise ValueError("response_range is (low, high), 0 < low < high")
    sources = _argument_sources(acceleration, states, names)
    for key in record:
        if key not in ("kind", "function", "source"):
            raise ValueError(f"{key!r} is not a keyword of python_model")

    # One call in Python first: a wrong return shape or a failure is one clear error, not a NaN run.
    probe = [0.0] * (2 * dof)
    try:
        r = acceleration(**_arguments(sources, probe, 0.0, values))
        r = np.asarray(r, dtype=float).reshape(-1)
    except Exception as e:  # noqa: BLE001
        raise ValueError(f"the acceleration function fails at the origin: {type(e).__name__}: {e}") from e
    if r.size != dof:
        raise ValueError(f"the acceleration function returns {r.size} number(s); a model of {dof} coordinate(s) "
                         f"returns {'a number' if dof == 1 else 'a pair'}")

    owner, address, why = None, None, None
    if jit is not False:
        try:
            import numba  # noqa: F401
        except ImportError:
            why = "numba is not installed"
            if jit:
                raise ImportError("jit=True needs numba (pip install numba)") from None
        if why is None:
            owner = FunctionOwner(acceleration, "numba")
            try:
                address, owner.callable = _numba_callable(acceleration, sources, 2 * dof, dof, len(names))
            except Exception as e:  # noqa: BLE001 (numba's typing errors are many kinds)
                if jit:
                    raise ValueError(f"numba cannot compile the acceleration function: {e}") from e
                why = f"numba cannot compile it ({type(e).__name__}: {str(e).splitlines()[0] if str(e) else ''})"
    if address is None:
        owner = FunctionOwner(acceleration, "python")
        address, owner.callable = _interpreted_callable(owner, sources, dof)
        if jit is None:
            warnings.warn(f"escapade: {getattr(acceleration, '__name__', 'the model')} runs in the Python "
                          f"interpreter ({why}): hundreds of times slower than compiled, minutes "
                          "for one landscape; see docs/howto/new_model.md (pip install numba, or "
                          "escapade.polynomial)",
                          SlowModelWarning, stacklevel=2)
    function = getattr(acceleration, "py_func", acceleration)
    record = {
        "kind": "python" if dof == 1 else "python2",
        "coordinates": coordinates,
        "velocities": velocities,
        "parameters": dict(zip(names, values)),
        "help": {name: help.get(name, "") for name in names},
        "noise": noise.tolist(),
        "guesses": guesses,
        "response_range": response_range,
        "function": f"{getattr(function, '__module__', '?')}.{getattr(function, '__qualname__', '?')}",
        "source": _source(acceleration),
        "jit": owner.jit,
    }
    cls = _core.PythonModel1 if dof == 1 else _core.PythonModel2
    return cls(record, names, values, [help.get(name, "") for name in names], noise.reshape(-1).tolist(), guesses,
               response_range or [], address, owner)


def _owner_of(args, kwargs):
    model = args[0] if args else kwargs.get("model")
    return getattr(model, "function_owner", None) if isinstance(model, (_core.PythonModel1, _core.PythonModel2)) else None


def raises_model_errors(function):
    """The function, raising the exception a model's interpreted function raised during the call
    (the trial it broke was stopped with NaN accelerations; its result is not to be used)."""
    @functools.wraps(function)
    def wrapper(*args, **kwargs):
        owner = _owner_of(args, kwargs)
        if owner is not None:
            owner.error = None
        try:
            result = function(*args, **kwargs)
        except BaseException:
            _raise_pending(owner)
            raise
        _raise_pending(owner)
        return result
    return wrapper


def _raise_pending(owner):
    if owner is not None and owner.error is not None:
        error, owner.error = owner.error, None
        if isinstance(error, KeyboardInterrupt):  # Ctrl-C while the function ran: the user's stop, not a bug
            raise error
        raise RuntimeError(f"the model's function raised {type(error).__name__}: {error}") from error
