"""The Python layer over the binding: one schema with the commands (the same keys and values as
escape_mc's JSON for the same seed), result objects, statistics against a plain numpy
Kaplan-Meier, error messages identical to the command's, progress, Ctrl-C, pickling and
docstrings."""
import inspect
import json
import os
import pickle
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


def numpy_kaplan_meier(escaped, periods):
    """Product-limit estimate written out: at each escape period t, S *= 1 - d / n with n the
    trials whose period is >= t (censored and diverged trials are losses at their period)."""
    times = np.unique(periods[escaped])
    s, out = 1.0, [1.0]
    for t in times:
        n = np.sum(periods >= t)
        d = np.sum((periods == t) & escaped)
        s *= 1.0 - d / n
        out.append(s)
    return np.r_[0.0, times], np.array(out)


def test_result_objects_are_dicts_with_a_summary_and_attributes_at_every_level(run):
    assert isinstance(run, escapade.EnsembleResult) and isinstance(run, dict)
    assert run.trials.periods is run["trials"]["periods"]
    assert run.statistics.escape_rate.rate_per_period == run["statistics"]["escape_rate"]["rate_per_period"]
    text = repr(run)
    st = run["statistics"]
    assert text.startswith("EnsembleResult(duffing sigma=0.012")
    assert f"escaped {st['escaped']}, censored {st['censored']}, diverged {st['diverged']}" in text
    with pytest.raises(AttributeError):
        run.no_such_key


def test_the_trials_table_is_columns_of_numpy_arrays(run):
    t = run["trials"]
    assert list(t) == ["trial", "outcome", "periods", "destination", "x", "v"]
    assert t["periods"].dtype == np.int64 and t["x"].dtype == np.float64
    # From high the one destination is low: named on every escaped trial, empty on the others.
    assert list(np.unique(t["destination"][t["outcome"] == "escaped"])) == ["low"]
    assert set(t["destination"][t["outcome"] != "escaped"]) <= {""}
    np.testing.assert_array_equal(t["trial"], np.arange(48))
    # One outcome encoding, the CSV's: strings, compared elementwise.
    assert set(np.unique(t["outcome"])) <= set(escapade.OUTCOMES)
    assert (t["outcome"] == "escaped").sum() == run["statistics"]["escaped"]


def test_settings_carry_parameters_seed_scheme_and_version(run):
    s = run["settings"]
    assert s["sigma"] == 0.012 and s["trials"] == 48 and s["periods"] == 150 and s["seed"] == 7
    assert s["model"] == dict(kind="duffing", eta=0.009, alpha=1.0, beta=-0.48, F=0.007, Omega=0.9, gamma=0.0, delta=0.0)
    assert s["scheme"] == "ou-strang" and s["version"] == escapade.__version__  # the default scheme
    assert s["steps_per_period"] == round(escapade.Duffing().period / 1e-3)
    # The record's model builds the model again.
    assert escapade.Duffing(**s["model"]) == escapade.Duffing()
    assert escapade.model_from_dict(run) == escapade.Duffing()


def test_statistics_against_a_numpy_kaplan_meier(run):
    st, t = run["statistics"], run["trials"]
    escaped = t["outcome"] == "escaped"
    assert st["trials"] == 48
    assert [st["escaped"], st["censored"], st["diverged"]] == [int(np.sum(t["outcome"] == o)) for o in escapade.OUTCOMES]
    times, s = numpy_kaplan_meier(escaped, t["periods"])
    km = st["survival_kaplan_meier"]
    np.testing.assert_array_equal(km["time"], times)
    np.testing.assert_allclose(km["survival"], s, rtol=1e-12)
    median = times[np.argmax(s <= 0.5)] if np.any(s <= 0.5) else None
    assert st["median_escape_period"]["reached"] == bool(np.any(s <= 0.5))
    assert st["median_escape_period"]["value"] == median
    # The rate: escapes after the tail start over the exposure after it (exponential MLE).
    tail = run["settings"]["tail_start"]
    events = np.sum(escaped & (t["periods"] > tail))
    exposure = np.sum(np.clip(t["periods"] - tail, 0, None))
    rate = st["escape_rate"]
    assert rate["events"] == events
    assert rate["rate_per_period"] == pytest.approx(events / exposure, rel=1e-12)
    assert rate["lower"] < rate["rate_per_period"] < rate["upper"]


def test_escape_statistics_of_the_arrays_is_the_runs(run):
    t = run["trials"]
    again = escapade.escape_statistics(t["outcome"], t["periods"], tail_start=run["settings"]["tail_start"], seed=7,
                                       horizon=run["settings"]["periods"])
    for key in ("escaped", "censored", "diverged", "median_escape_period", "lower_quartile", "upper_quartile",
                "escape_rate"):
        assert again[key] == run["statistics"][key], key


def _same(a, b, path=""):
    """Equal records: the same keys at every level and the same values (arrays elementwise)."""
    if isinstance(a, dict):
        assert isinstance(b, dict) and set(a) == set(b), (path, sorted(set(a) ^ set(b)))
        for k in a:
            _same(a[k], b[k], f"{path}.{k}")
    elif isinstance(a, (list, tuple)) and any(isinstance(x, dict) for x in a):  # records, one by one
        assert isinstance(b, (list, tuple)) and len(a) == len(b), path
        for i, (x, y) in enumerate(zip(a, b)):
            _same(x, y, f"{path}[{i}]")
    elif isinstance(a, (list, tuple, np.ndarray)):
        a, b = np.asarray(a, dtype=object if np.asarray(a).dtype == object else None), np.asarray(b)
        assert a.shape == b.shape, path
        if a.dtype.kind in "fc" or b.dtype.kind in "fc":
            np.testing.assert_array_equal(np.asarray(a, float), np.asarray(b, float), err_msg=path)
        else:
            assert a.tolist() == b.tolist(), path
    else:
        assert a == b, (path, a, b)


def test_escape_mc_json_and_run_ensemble_are_one_schema(escape_mc, tmp_path, paper_model):
    """Same seed, same settings: every key of the command's JSON is in the Python result with the
    same value (the wall time aside), and the CSV's columns are the result's 'trials'."""
    args = dict(sigma=0.012, trials=40, periods=120, dt=1e-3, seed=9)
    r = subprocess.run([escape_mc, *[f"--{k}={v}" for k, v in args.items()], "--no-progress",
                        "--csv", str(tmp_path / "t.csv"), "--json", str(tmp_path / "s.json")],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    cli = json.loads((tmp_path / "s.json").read_text())
    py = escapade.run_ensemble(paper_model, **args)
    assert set(py) == set(cli) | {"trials"}
    cli.pop("wall_seconds")
    _same(cli, {k: v for k, v in py.items() if k not in ("trials", "wall_seconds")})
    lines = [line for line in (tmp_path / "t.csv").read_text().splitlines() if not line.startswith("#")]
    header, rows = lines[0].split(","), [line.split(",") for line in lines[1:]]
    assert header == list(py["trials"])
    for k, name in enumerate(header):
        column = py["trials"][name]
        cells = [row[k] for row in rows]
        if column.dtype.kind == "U":
            assert cells == column.tolist(), name
        else:  # integers as integers, doubles with 17 digits: an exact round trip
            np.testing.assert_array_equal(np.array(cells, dtype=column.dtype), column, err_msg=name)


@pytest.mark.parametrize("flag, kwargs", [
    ("--sigma=-1", dict(sigma=-1.0)),
    ("--trials=0", dict(trials=0)),
    ("--dt=10", dict(dt=10.0)),
    ("--scheme=leapfrog", dict(scheme="leapfrog")),
])
def test_errors_have_the_commands_message(escape_mc, tmp_path, paper_model, flag, kwargs):
    r = subprocess.run([escape_mc, flag, "--csv", str(tmp_path / "t.csv"), "--json", str(tmp_path / "s.json")],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2
    message = r.stderr.strip().removeprefix("escape_mc: error: ")
    args = dict(sigma=0.01, trials=2, periods=2, dt=1e-3)
    args.update(kwargs)
    sigma = args.pop("sigma")
    with pytest.raises(ValueError) as e:
        escapade.run_ensemble(paper_model, sigma, **args)
    assert str(e.value) == message


def test_options_after_model_and_sigma_are_keywords_only(paper_model):
    with pytest.raises(TypeError):
        escapade.run_ensemble(paper_model, 0.01, 2, 2)


def test_models_check_their_parameters():
    with pytest.raises(ValueError, match="eta must be a finite number"):
        escapade.Duffing(eta=float("nan"))
    with pytest.raises(ValueError, match="'etaa' is not a parameter of duffing"):
        escapade.Duffing(etaa=0.01)
    m = escapade.Duffing()
    with pytest.raises(ValueError, match="Omega must be positive"):
        m.Omega = -1.0
    assert m.Omega == 0.9  # a refused value leaves the model as it was


def test_models_and_results_pickle(run):
    for model in (escapade.Duffing(beta=0.3), escapade.DuffingOU(tau_c=0.2), escapade.DuffingBandpass(bandwidth=2.0)):
        again = pickle.loads(pickle.dumps(model))
        assert type(again) is type(model) and again == model
    back = pickle.loads(pickle.dumps(run))
    assert type(back) is escapade.EnsembleResult
    np.testing.assert_array_equal(back.trials.periods, run.trials.periods)
    assert back.statistics.escape_rate == run.statistics.escape_rate


def test_other_errors_are_value_errors_with_their_message(paper_model):
    with pytest.raises(ValueError, match="^the box needs x_min < x_max$"):
        escapade.basins(paper_model, x_min=1.0, x_max=-1.0)
    with pytest.raises(ValueError, match="outcome and periods"):
        escapade.escape_statistics(["escaped"] * 3, np.zeros(2, np.int64), tail_start=0)
    with pytest.raises(ValueError, match="an outcome is 'escaped', 'censored' or 'diverged', not 'gone'"):
        escapade.escape_statistics(["gone", "escaped"], np.ones(2, np.int64), tail_start=0)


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
    lambda m, progress: escapade.run_ensemble(m, sigma=0.001, trials=64, periods=5000, dt=1e-4, progress=progress),
    lambda m, progress: escapade.basins(m, nx=3000, nv=3000, progress=progress),
], ids=["run_ensemble", "basins"])
def test_ctrl_c_raises_keyboard_interrupt_promptly(paper_model, call):
    """SIGINT once the run is seen working (its first progress report: the set-up of attractors and
    capture balls, which does not poll, is over): KeyboardInterrupt within two seconds (the poll is
    every 0.1 s, a period of a lane block a few hundredths; the bound leaves room for a loaded
    machine), though the runs take far longer (the ensemble about half a minute on two cores, the
    basins ten seconds). The ensemble's interrupt carries the trials done so far, the running ones
    censored where they stopped, as escape_mc writes them."""
    if threading.current_thread() is not threading.main_thread():
        pytest.fail("signals reach the main thread only: run pytest in the main thread")
    sent = []

    def working(done, total):  # the event the test needs: the run's loop is polling
        if not sent:
            sent.append(time.perf_counter())
            os.kill(os.getpid(), signal.SIGINT)

    with pytest.raises(KeyboardInterrupt) as e:
        call(paper_model, working)
    assert sent and time.perf_counter() - sent[0] < 2.0
    partial = getattr(e.value, "result", None)
    if partial is not None:
        assert isinstance(partial, escapade.EnsembleResult) and partial["interrupted"] is True
        assert partial["statistics"]["trials"] == 64 and partial["statistics"]["censored"] >= 1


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
