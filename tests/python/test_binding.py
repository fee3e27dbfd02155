"""The Python binding against independent computations: scipy's integrator for the orbits, a plain
numpy Euler-Maruyama on the same noise for the escape times."""
import threading
import time

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import escapade


def scipy_period_map(model, y0):
    def f(t, y):
        x, v = y
        return [v, model.F * np.cos(model.Omega * t) - model.eta * v - model.alpha * x - model.beta * x**3]

    sol = solve_ivp(f, (0.0, model.period), y0, method="DOP853", rtol=1e-12, atol=1e-14)
    return sol.y[:, -1]


def complex_multipliers(orbit):
    """The record's Floquet multipliers, rows of (real, imaginary), as complex numbers."""
    mu = orbit["floquet_multipliers"]
    return mu[:, 0] + 1j * mu[:, 1]


def test_orbits_are_fixed_points_of_scipys_period_map(paper_model):
    orbits = escapade.periodic_orbits(paper_model)
    assert [o["stability"] for o in orbits] == ["stable", "saddle", "stable"]
    for o in orbits:
        y0 = o["section_point"]
        assert y0.dtype == np.float64 and y0.shape == (2,)
        np.testing.assert_allclose(scipy_period_map(paper_model, y0), y0, atol=1e-9)


def test_multipliers_match_a_finite_difference_monodromy(paper_model):
    saddle = escapade.periodic_orbits(paper_model)[1]
    y0, h = saddle["section_point"], 1e-6
    columns = [(scipy_period_map(paper_model, y0 + e) - scipy_period_map(paper_model, y0 - e)) / (2 * h)
               for e in (np.array([h, 0.0]), np.array([0.0, h]))]
    monodromy = np.column_stack(columns)
    np.testing.assert_allclose(saddle["monodromy"], monodromy, atol=1e-6)
    expected = sorted(np.linalg.eigvals(monodromy), key=abs, reverse=True)
    np.testing.assert_allclose(complex_multipliers(saddle), expected, atol=1e-6)


def test_a_single_attractor_is_a_value_error():
    with pytest.raises(ValueError, match="no other attractor to escape to"):
        escapade.attractors(escapade.Duffing(Omega=0.7))


def test_bad_arguments_are_value_errors(paper_model):
    with pytest.raises(ValueError, match="sigma"):
        escapade.run_ensemble(paper_model, sigma=-1.0, trials=2, periods=2, dt=1e-3)
    with pytest.raises(ValueError, match="trials"):
        escapade.run_ensemble(paper_model, sigma=0.01, trials=0, periods=2, dt=1e-3)
    with pytest.raises(ValueError, match="start"):
        escapade.run_ensemble(paper_model, sigma=0.01, trials=2, periods=2, dt=1e-3, start="middle")


def test_ensemble_table_and_thread_invariance(paper_model):
    kwargs = dict(sigma=0.012, trials=24, periods=80, dt=1e-3, seed=3)
    one = escapade.run_ensemble(paper_model, threads=1, **kwargs)["trials"]
    two = escapade.run_ensemble(paper_model, threads=2, **kwargs)["trials"]
    assert one["trial"].dtype == np.int64 and one["periods"].dtype == np.int64 and one["outcome"].dtype.kind == "U"
    assert one["x"].shape == (24,)
    np.testing.assert_array_equal(one["trial"], np.arange(24))
    for key in ("outcome", "periods", "x", "v"):
        np.testing.assert_array_equal(one[key], two[key])


def test_the_gil_is_released_during_a_run(paper_model):
    ticks = []
    worker = threading.Thread(
        target=escapade.run_ensemble, args=(paper_model,), kwargs=dict(sigma=0.001, trials=16, periods=300, dt=1e-4))
    worker.start()
    while worker.is_alive():
        ticks.append(time.perf_counter())
        time.sleep(0.01)
    worker.join()
    assert len(ticks) > 20  # the main thread kept running Python while the ensemble ran


def test_escape_periods_agree_with_a_plain_numpy_euler_maruyama(paper_model):
    """The same noise (escapade.normals) stepped by an independent numpy implementation must give the
    same escape periods: rounding differences can only move a trial that sits on the capture boundary."""
    sigma, dt, seed, trials, horizon = 0.018, 1e-3, 11, 32, 60
    run = escapade.run_ensemble(paper_model, sigma=sigma, trials=trials, periods=horizon, dt=dt, seed=seed,
                                scheme="euler-maruyama")
    problem = run["problem"]
    n, dt_eff = run["settings"]["steps_per_period"], run["settings"]["dt_eff"]
    assert dt_eff == pytest.approx(paper_model.period / round(paper_model.period / dt), rel=1e-15)

    m = paper_model
    forcing = m.F * np.cos(m.Omega * (np.arange(n) * dt_eff))
    x = np.full(trials, problem["attractors"]["high"]["section_point"][0])
    v = np.full(trials, problem["attractors"]["high"]["section_point"][1])
    escape = np.full(trials, -1)
    center, radius = problem["escape_criterion"]["capture_center"], problem["escape_criterion"]["capture_radius"]
    for period in range(1, horizon + 1):
        z = np.stack([escapade.normals(seed, t, n, (period - 1) * n, n) for t in range(trials)], axis=1)
        for k in range(n):
            a = forcing[k] - m.eta * v - m.alpha * x - m.beta * x**3
            x, v = x + v * dt_eff, v + a * dt_eff + sigma * np.sqrt(dt_eff) * z[k]
        inside = (x - center[0]) ** 2 + (v - center[1]) ** 2 < radius**2
        newly = inside & (escape < 0)
        escape[newly] = period
        x[escape > 0], v[escape > 0] = 0.0, 0.0
        if np.all(escape > 0):
            break
    t = run["trials"]
    ours = np.where(t["outcome"] == "escaped", t["periods"], -1)
    assert (escape > 0).sum() >= 16  # enough escapes for the comparison to mean something
    assert (ours == escape).sum() >= trials - 1
    assert np.all(np.abs(ours - escape)[(ours > 0) & (escape > 0)] <= 1)


def test_replay_matches_the_ensemble_row(paper_model):
    kwargs = dict(sigma=0.012, periods=80, dt=1e-3, seed=5)
    run = escapade.run_ensemble(paper_model, trials=20, **kwargs)["trials"]
    r = escapade.replay_trial(paper_model, trial=13, **kwargs)
    assert r["periods"] == run["periods"][13] and r["outcome"] == run["outcome"][13]
    assert r["section_points"].shape == (r["periods"], 2) and r["state_names"] == ["x", "v"]
    np.testing.assert_array_equal(r["section_points"][-1], [run["x"][13], run["v"][13]])
