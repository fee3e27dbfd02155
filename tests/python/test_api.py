"""The Python layer over the binding: result objects, statistics against a plain numpy
Kaplan-Meier and against escape_mc's JSON, error messages identical to the command's, progress,
Ctrl-C and docstrings."""
import inspect
import json
import os
import signal
import subprocess
import threading
import time

import numpy as np
import pytest

import escapade


@pytest.fixture(scope="module")
def run(paper_model):
    return escapade.run_ensemble(paper_model, sigma=0.012, trials=48, periods=150, dt=1e-3, seed=7)


def numpy_kaplan_meier(outcome, periods):
    """Product-limit estimate written out: at each escape period t, S *= 1 - d / n with n the
    trials whose period is >= t (censored and diverged trials are losses at their period)."""
    times = np.unique(periods[outcome == 0])
    s, out = 1.0, [1.0]
    for t in times:
        n = np.sum(periods >= t)
        d = np.sum((periods == t) & (outcome == 0))
        s *= 1.0 - d / n
        out.append(s)
    return np.r_[0.0, times], np.array(out)


def test_result_objects_are_dicts_with_a_summary(run):
    assert isinstance(run, escapade.EnsembleResult) and isinstance(run, dict)
    assert run.periods is run["periods"]
    text = repr(run)
    st = run["statistics"]
    assert text.startswith("EnsembleResult(sigma=0.012")
    assert f"escaped {st['escaped']}, censored {st['censored']}, diverged {st['diverged']}" in text
    assert "periods: array(48,) int64" in text
    with pytest.raises(AttributeError):
        run.no_such_key


def test_settings_carry_parameters_seed_scheme_and_version(run):
    s = run["settings"]
    assert s["sigma"] == 0.012 and s["trials"] == 48 and s["periods"] == 150 and s["seed"] == 7
    assert s["model"] == dict(eta=0.009, alpha=1.0, beta=-0.48, F=0.007, Omega=0.9)
    assert s["scheme"] == "euler-maruyama" and s["version"] == escapade.__version__
    assert s["steps_per_period"] == round(escapade.Duffing().period / 1e-3)


def test_statistics_against_a_numpy_kaplan_meier(run):
    st = run["statistics"]
    assert st["trials"] == 48
    assert [st["escaped"], st["censored"], st["diverged"]] == np.bincount(run["outcome"], minlength=3).tolist()
    t, s = numpy_kaplan_meier(run["outcome"], run["periods"])
    np.testing.assert_array_equal(st["survival"]["time"], t)
    np.testing.assert_allclose(st["survival"]["survival"], s, rtol=1e-12)
    median = t[np.argmax(s <= 0.5)] if np.any(s <= 0.5) else np.nan
    assert st["median"]["reached"] == bool(np.any(s <= 0.5))
    np.testing.assert_equal(st["median"]["value"], median)
    # The rate: escapes after the tail start over the exposure after it (exponential MLE).
    tail = run["settings"]["tail_start"]
    events = np.sum((run["outcome"] == 0) & (run["periods"] > tail))
    exposure = np.sum(np.clip(run["periods"] - tail, 0, None))
    assert st["rate"]["events"] == events
    assert st["rate"]["rate"] == pytest.approx(events / exposure, rel=1e-12)
    assert st["rate"]["lower"] < st["rate"]["rate"] < st["rate"]["upper"]


def test_escape_statistics_of_the_arrays_is_the_runs(run):
    again = escapade.escape_statistics(run["outcome"], run["periods"], tail_start=run["settings"]["tail_start"], seed=7)
    for key in ("escaped", "censored", "diverged", "median", "lower_quartile", "upper_quartile", "rate"):
        assert again[key] == run["statistics"][key], key


def test_statistics_agree_with_escape_mc(escape_mc, tmp_path, paper_model):
    args = dict(sigma=0.012, trials=40, periods=120, dt=1e-3, seed=9)
    r = subprocess.run([escape_mc, *[f"--{k}={v}" for k, v in args.items()], "--no-progress",
                        "--csv", str(tmp_path / "t.csv"), "--json", str(tmp_path / "s.json")],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    cli = json.loads((tmp_path / "s.json").read_text())
    py = escapade.run_ensemble(paper_model, **args)
    assert cli["settings"]["steps_per_period"] == py["settings"]["steps_per_period"]
    for key in ("escaped", "censored", "diverged"):
        assert cli["statistics"][key] == py["statistics"][key]
    assert cli["settings"]["scheme"] == py["settings"]["scheme"]
    rate = cli["statistics"]["escape_rate"]
    assert rate["rate_per_period"] == pytest.approx(py["statistics"]["rate"]["rate"], rel=1e-12)
    assert rate["tail_start"] == py["statistics"]["rate"]["tail_start"]
    assert rate["upper"] == pytest.approx(py["statistics"]["rate"]["upper"], rel=1e-12)
    median = cli["statistics"]["median_escape_period"]
    assert median["reached"] == py["statistics"]["median"]["reached"]
    assert median["lower"] == py["statistics"]["median"]["lower"]
    np.testing.assert_allclose(cli["survival_kaplan_meier"]["survival"], py["statistics"]["survival"]["survival"])
    np.testing.assert_allclose(cli["survival_resampled"]["mean"], py["statistics"]["survival_resampled"]["mean"])


@pytest.mark.parametrize("flag, kwargs", [
    ("--sigma=-1", dict(sigma=-1.0)),
    ("--trials=0", dict(trials=0)),
    ("--dt=10", dict(dt=10.0)),
])
def test_errors_have_the_commands_message(escape_mc, tmp_path, paper_model, flag, kwargs):
    r = subprocess.run([escape_mc, flag, "--csv", str(tmp_path / "t.csv"), "--json", str(tmp_path / "s.json")],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2
    message = r.stderr.strip().removeprefix("escape_mc: error: ")
    args = dict(sigma=0.01, trials=2, periods=2, dt=1e-3)
    args.update(kwargs)
    with pytest.raises(ValueError) as e:
        escapade.run_ensemble(paper_model, **args)
    assert str(e.value) == message


def test_other_errors_are_value_errors_with_their_message(paper_model):
    with pytest.raises(ValueError, match="^the box needs x_min < x_max$"):
        escapade.basins(paper_model, x_min=1.0, x_max=-1.0)
    with pytest.raises(ValueError, match="outcome and periods"):
        escapade.escape_statistics(np.zeros(3, np.uint8), np.zeros(2, np.int64), tail_start=0)
    with pytest.raises(ValueError, match="outcome codes"):
        escapade.escape_statistics(np.full(2, 7, np.uint8), np.ones(2, np.int64), tail_start=0)


def test_progress_callback_counts_trial_periods(paper_model):
    calls = []
    escapade.run_ensemble(paper_model, sigma=0.0045, trials=16, periods=400, dt=1e-4,
                          progress=lambda done, total: calls.append((done, total)))
    assert len(calls) >= 2
    done = [d for d, _ in calls]
    assert all(t == 16 * 400 for _, t in calls)
    assert done == sorted(done) and 0 <= done[0] and done[-1] <= 16 * 400
    assert done[-1] >= 0.95 * 16 * 400


def test_progress_true_draws_a_tqdm_bar(paper_model, capsys):
    escapade.basins(paper_model, nx=41, nv=41, progress=True)
    err = capsys.readouterr().err
    assert "basins Omega=0.9" in err and "point" in err


def test_a_failing_callback_stops_the_run_with_its_exception(paper_model):
    def boom(done, total):
        raise RuntimeError("stop here")

    t0 = time.perf_counter()
    with pytest.raises(RuntimeError, match="stop here"):
        escapade.run_ensemble(paper_model, sigma=0.001, trials=32, periods=5000, dt=1e-4, progress=boom)
    assert time.perf_counter() - t0 < 5  # the run itself needs minutes


@pytest.mark.parametrize("call", [
    lambda m: escapade.run_ensemble(m, sigma=0.001, trials=64, periods=5000, dt=1e-4),
    lambda m: escapade.basins(m, nx=3000, nv=3000),
], ids=["run_ensemble", "basins"])
def test_ctrl_c_raises_keyboard_interrupt_promptly(paper_model, call):
    """SIGINT 3 s into the run (past the set-up of attractors and capture balls, about a second,
    which does not poll): KeyboardInterrupt within a second (the poll is every 0.1 s, a period of
    a lane block a few hundredths), though the runs take far longer (the ensemble about half a
    minute on two cores, the basins ten seconds)."""
    if threading.current_thread() is not threading.main_thread():
        pytest.skip("signals reach the main thread only")
    sent = []
    timer = threading.Timer(3.0, lambda: (sent.append(time.perf_counter()), os.kill(os.getpid(), signal.SIGINT)))
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        call(paper_model)
    assert sent and time.perf_counter() - sent[0] < 1.0


def test_every_public_function_has_a_docstring():
    public = [n for n in dir(escapade) if not n.startswith("_")]
    functions = [n for n in public if callable(getattr(escapade, n))]
    assert len(functions) >= 25
    for n in functions:
        doc = inspect.getdoc(getattr(escapade, n)) or ""
        assert len(doc) > 30, n


@pytest.mark.parametrize("call", [
    lambda m: escapade.attractors(m),
    lambda m: escapade.basins(m, nx=301, nv=301),
    lambda m: escapade.frequency_response(m),
], ids=["attractors", "basins", "frequency_response"])
def test_other_runs_release_the_gil(paper_model, call):
    ticks = []
    worker = threading.Thread(target=call, args=(paper_model,))
    t0 = time.perf_counter()
    worker.start()
    while worker.is_alive():
        ticks.append(time.perf_counter())
        time.sleep(0.005)
    worker.join()
    # The main thread ran Python all along: a tick at least every 50 ms on average.
    assert len(ticks) >= (time.perf_counter() - t0) / 0.05
