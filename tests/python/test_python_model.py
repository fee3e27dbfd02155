"""Models from a Python function (escapade.python_model), compiled by numba and interpreted, against
the compiled models they spell (the paper's Duffing, two coupled beams: the same drift, orbits and
Monte Carlo trials), a model no polynomial spells (a pendulum, its orbit checked by scipy's
integrator), and the refusals: one ValueError naming the problem."""
import json
import math
import subprocess
import warnings

import jsonschema
import numpy as np
import pytest
from scipy.integrate import solve_ivp

import escapade
from conftest import ROOT

PAPER = dict(eta=0.009, alpha=1.0, beta=-0.48, F=0.007, Omega=0.9)


# The arguments in an order of the function's own: the model passes each by its name.
def beam(F, theta, v, beta, x, alpha, eta):
    return F * np.cos(theta) - eta * v - alpha * x - beta * x**3


def random_states(n, dim, seed=3):
    rng = np.random.default_rng(seed)
    return rng.uniform(-1.5, 1.5, size=(n, dim)), rng.uniform(-5, 5, size=n)


def test_a_python_duffing_has_the_compiled_drift_orbits_and_trials():
    m = escapade.python_model(beam, parameters=PAPER)
    d = escapade.Duffing()
    assert m.kind == "python" and m.state_names == ["x", "v"] and m.beta == -0.48
    assert m.function_owner.jit == "numba"
    states, times = random_states(50, 2)
    for y, t in zip(states, times):
        assert m.drift(t, y) == pytest.approx(d.drift(t, y), rel=1e-14, abs=1e-15)
    lm, ld = escapade.landscape(m), escapade.landscape(d)
    assert [o["name"] for o in lm["orbits"]] == [o["name"] for o in ld["orbits"]] == ["low", "saddle", "high"]
    for a, b in zip(lm["orbits"], ld["orbits"]):
        assert a["section_point"] == pytest.approx(b["section_point"], abs=1e-8)
        assert a["stability"] == b["stability"]
    # The same noise through the same force law (to rounding): the same trials. Rounding can move
    # a trial that lingers by the saddle orbit; none does in these.
    kw = dict(trials=48, periods=3000, seed=4, progress=False, scheme="euler-maruyama", steps_per_period=1024,
              threads=2)
    a, b = escapade.run_ensemble(d, 0.006, **kw), escapade.run_ensemble(m, 0.006, **kw)
    assert a["trials"]["outcome"].tolist() == b["trials"]["outcome"].tolist()
    assert a["trials"]["periods"].tolist() == b["trials"]["periods"].tolist()
    assert np.allclose(a["trials"]["x"], b["trials"]["x"], rtol=0, atol=1e-6)
    assert sum(o == "escaped" for o in a["trials"]["outcome"]) >= 5  # the comparison covers escapes
    # The record names the function, its source and the path that ran it, and rebuilds the model.
    rec = b["settings"]["model"]
    assert rec["kind"] == "python" and rec["function"].endswith(".beam") and "def beam" in rec["source"]
    assert rec["jit"] == "numba" and rec["parameters"]["eta"] == 0.009
    schema = json.loads((ROOT / "docs" / "schemas" / "escape_mc_summary.schema.json").read_text())
    branch = next(b for b in schema["$defs"]["model"]["oneOf"] if b["title"] == "python")
    jsonschema.Draft202012Validator(branch).validate(json.loads(json.dumps(rec, default=lambda a: a.tolist())))
    with pytest.raises(ValueError, match="python_model"):
        escapade.model_from_dict(rec)
    again = escapade.python_model(beam, **rec)  # as the docs say, the record's "jit" included
    assert again == m and again.function_owner.jit == "numba" and again.replace(eta=0.01).eta == 0.01
    # The quasipotential (the action plot) through the function's finite-difference Jacobian:
    # 2e-9 apart when measured.
    qm = escapade.quasipotential(m, method="shooting", prefactor=False, progress=False)
    qd = escapade.quasipotential(d, method="shooting", prefactor=False, progress=False)
    assert qm["barrier"] == pytest.approx(qd["barrier"], rel=1e-6)


def test_the_interpreted_path_calls_the_same_function():
    # A landscape interpreted takes minutes (every Newton step integrates a period of the
    # variational equations through the interpreter): the drift and one orbit here.
    m = escapade.python_model(beam, parameters=PAPER, jit=False)
    d = escapade.Duffing()
    assert m.function_owner.jit == "python"
    states, times = random_states(50, 2)
    for y, t in zip(states, times):
        assert m.drift(t, y) == pytest.approx(d.drift(t, y), rel=1e-14, abs=1e-15)
    high = {o["name"]: o for o in escapade.landscape(d)["orbits"]}["high"]
    o = escapade.shoot(m, high["section_point"] + 0.01, steps_per_period=256)
    assert o is not None and o["stability"] == "stable"
    assert o["section_point"] == pytest.approx(escapade.shoot(d, high["section_point"] + 0.01,
                                                              steps_per_period=256)["section_point"], abs=1e-8)


def test_two_coupled_beams_from_python_have_the_compiled_arrays_orbits():
    def pair(x1, x2, v1, v2, theta, eta, alpha, beta, F, kappa):
        f = F * np.cos(theta)
        return (f - eta * v1 - alpha * x1 - beta * x1**3 + kappa * (x2 - x1),
                f - eta * v2 - alpha * x2 - beta * x2**3 + kappa * (x1 - x2))
    m = escapade.python_model(pair, coordinates=["x1", "x2"], parameters=dict(PAPER, kappa=0.05))
    assert m.kind == "python2" and m.state_names == ["x1", "x2", "v1", "v2"]
    d = escapade.DuffingArray2(kappa=0.05)
    lm, ld = escapade.landscape(m), escapade.landscape(d)
    assert len(lm["orbits"]) == len(ld["orbits"]) >= 5
    for o in ld["orbits"]:  # the array names its orbits (HL); a function model numbers them
        nearest = min(lm["orbits"], key=lambda q: np.linalg.norm(np.subtract(q["section_point"], o["section_point"])))
        assert nearest["section_point"] == pytest.approx(o["section_point"], abs=1e-7)
        assert nearest["stability"] == o["stability"]


def test_a_pendulum_no_polynomial_spells_has_orbits_scipy_confirms():
    # x'' + eta x' + sin x = F cos(Omega t): a forced pendulum, its restoring force not a polynomial.
    def pendulum(x, v, theta, eta, F):
        return F * math.cos(theta) - eta * v - math.sin(x)
    m = escapade.python_model(pendulum, parameters=dict(eta=0.1, F=0.05, Omega=0.9))
    l = escapade.landscape(m)
    stable = [o for o in l["orbits"] if o["stability"] == "stable"]
    assert stable
    T = 2 * math.pi / 0.9
    for o in stable:  # an independent integrator returns to the section point after one period
        y0 = np.array(o["section_point"])
        r = solve_ivp(lambda t, y: [y[1], 0.05 * math.cos(0.9 * t) - 0.1 * y[1] - math.sin(y[0])], (0, T), y0,
                      rtol=1e-11, atol=1e-12)
        assert r.y[:, -1] == pytest.approx(y0, abs=1e-7)
    # The small orbit about x = 0: its amplitude from the linear response, to O(F^2) relative.
    a = min(stable, key=lambda o: abs(o["section_point"][0]))["amplitudes"]["x"]
    assert a == pytest.approx(0.05 / math.hypot(1 - 0.81, 0.1 * 0.9), rel=0.1)


def test_an_error_in_an_interpreted_function_is_raised_not_a_result():
    calls = {"n": 0}

    def flaky(x, v, theta, eta, alpha, beta, F):
        calls["n"] += 1
        if calls["n"] > 5000:
            raise ZeroDivisionError("the user's bug")
        return F * math.cos(theta) - eta * v - alpha * x - beta * x**3
    m = escapade.python_model(flaky, parameters=PAPER, jit=False)
    with pytest.raises(RuntimeError, match="ZeroDivisionError: the user's bug"):
        escapade.shoot(m, [0.0, 0.0], steps_per_period=256)


def test_a_function_numba_cannot_compile_falls_back_with_a_warning():
    table = {"k": 1.0}  # a Python dict: numba's nopython mode cannot read it

    def dict_force(x, v, theta, F):
        return F * math.cos(theta) - table["k"] * x - 0.05 * v
    with pytest.warns(escapade.SlowModelWarning, match="numba cannot compile it"):
        m = escapade.python_model(dict_force, parameters=dict(F=0.01, Omega=0.9))
    assert m.function_owner.jit == "python"
    assert m.drift(0.0, [0.5, 0.1])[1] == pytest.approx(0.01 - 0.5 - 0.005)
    with pytest.raises(ValueError, match="numba cannot compile"):
        escapade.python_model(dict_force, parameters=dict(F=0.01, Omega=0.9), jit=True)


def test_arguments_pass_by_name_and_defaults_that_name_nothing_stay():
    def f(x, v, theta, k=2.0, F=0.1, eta=0.0):
        return F * math.cos(theta) - k * x - eta * v
    for jit in (True, False):
        m = escapade.python_model(f, parameters={"F": 0.3, "eta": 0.5, "Omega": 1.0}, jit=jit)
        assert m.drift(0.0, [0.25, 0.5])[1] == pytest.approx(0.3 - 2.0 * 0.25 - 0.5 * 0.5, rel=1e-15)
        rec = m.to_dict()
        assert escapade.python_model(f, **rec).function_owner.jit == ("numba" if jit else "python")


@pytest.mark.parametrize("call, message", [
    (lambda: escapade.python_model(lambda x, v, k: -k * x, parameters={"Omega": 1.0}),
     "argument 'k' is neither a state .x, v., theta nor a parameter .Omega."),
    (lambda: escapade.python_model(beam, parameters=dict(PAPER, eta=math.nan)), "'eta' must be a finite number"),
    (lambda: escapade.python_model(beam, parameters={k: v for k, v in PAPER.items() if k != "Omega"}), "need Omega"),
    (lambda: escapade.python_model(beam, parameters=PAPER, noise=[[1.0, 0.0]]), "1 x 1 matrix"),
    (lambda: escapade.python_model(lambda x, v: (x, v), parameters={"Omega": 1.0}), "returns 2 number"),
    (lambda: escapade.python_model(lambda x, v: 1 / 0, parameters={"Omega": 1.0}), "fails at the origin"),
    (lambda: escapade.python_model(beam, coordinates=["a", "b", "c"], parameters=PAPER), "1 or 2 coordinates"),
    (lambda: escapade.python_model(beam, parameters=PAPER, guesses=[[0.1]]), "finite state of 2"),
    (lambda: escapade.python_model(beam, parameters=PAPER, colour="red"), "'colour' is not a keyword"),
])
def test_a_bad_python_model_is_one_value_error(call, message):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", escapade.SlowModelWarning)
        with pytest.raises(ValueError, match=message):
            call()


def test_the_commands_refuse_a_python_model_in_one_line(escape_mc, tmp_path):
    m = escapade.python_model(beam, parameters=PAPER)
    r = escapade.run_ensemble(m, 0.006, trials=2, periods=10, seed=1, progress=False)
    path = tmp_path / "record.json"
    path.write_text(json.dumps({"model": r["settings"]["model"]}, default=lambda a: a.tolist()))
    for args in (["--system", "python"], ["--model", str(path)]):
        p = subprocess.run([escape_mc, *args, "--json", str(tmp_path / "out.json")], capture_output=True,
                           text=True, timeout=120)
        assert p.returncode == 2
        assert "a model from a Python function" in p.stderr and len(p.stderr.strip().splitlines()) == 1
        assert not (tmp_path / "out.json").exists()
