"""Rare escapes by splitting from Python and the escape_rate command: the record's conventions,
reproducibility, agreement with direct Monte Carlo, one-line errors with exit code 2."""
import json
import math
import subprocess

import pytest

import escapade
from conftest import built, wait_until_working

QUICK = dict(replicas=40, kill=2, runs=6, seed=3)


@pytest.fixture(scope="session")
def escape_rate():
    return built("escape_rate")


@pytest.fixture(scope="session")
def quick_result(paper_model):
    return escapade.rare_event_rate(paper_model, 0.0045, progress=False, **QUICK)


def test_record_carries_settings_and_a_rate_with_its_interval(quick_result, paper_model):
    r = quick_result
    s = r.settings
    assert s["version"] == escapade.__version__
    assert s["method"] == "splitting" and s["scheme"] == "ou-strang" and s["steps_per_period"] == 128
    assert s["seed"] == 3 and s["sigma"] == 0.0045 and s["score"] == "distance"
    assert s["model"]["Omega"] == paper_model.Omega
    rate = r.rate
    assert rate["runs"] == 6 and len(r.runs) == 6
    assert rate["lower"] <= rate["value"] <= rate["upper"]
    assert 0.0 < r.probability["value"] < 1.0
    assert r.trajectories >= QUICK["replicas"] * QUICK["runs"]
    # The rate is per period: nu p up to the reactive and return times' correction.
    for run in r.runs:
        nu_p = run["excursion_rate"] * run["probability"]
        assert run["rate_per_period"] == pytest.approx(nu_p, rel=0.5)
    assert "sigma=0.0045" in repr(r)


def test_same_seed_same_bits_for_any_thread_count(quick_result, paper_model):
    again = escapade.rare_event_rate(paper_model, 0.0045, progress=False, threads=1, **QUICK)
    assert [x["rate_per_period"] for x in again.runs] == [x["rate_per_period"] for x in quick_result.runs]
    other = escapade.rare_event_rate(paper_model, 0.0045, progress=False, **dict(QUICK, seed=4))
    assert other.rate["value"] != quick_result.rate["value"]


def test_agrees_with_direct_monte_carlo_where_both_run(paper_model):
    mc = escapade.run_ensemble(paper_model, 0.0045, trials=300, periods=20000, seed=11, progress=False)
    direct = mc.statistics.escape_rate
    split = escapade.rare_event_rate(paper_model, 0.0045, replicas=100, kill=5, runs=8, seed=12, progress=False)
    se = math.hypot((direct["upper"] - direct["lower"]) / (2 * 1.96), split.rate["standard_error"])
    assert abs(split.rate["value"] - direct["rate_per_period"]) <= 1.96 * se, (split.summary(), direct)


def test_command_writes_the_same_record(escape_rate, tmp_path, quick_result):
    out = tmp_path / "rate.json"
    args = [escape_rate, "--sigma", "0.0045", "--replicas", "40", "--kill", "2", "--runs", "6", "--seed", "3",
            "--no-progress", f"--json={out}"]
    r = subprocess.run(args, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    record = json.loads(out.read_text())
    assert set(record) == set(quick_result)
    assert record["rate"]["value"] == quick_result.rate["value"]  # the command and the binding: the same bits
    assert "escape rate" in r.stdout


@pytest.mark.parametrize("args, message", [
    (["--sigma", "0"], "sigma"),
    (["--score", "energy"], "score"),
    (["--kill", "40"], "kill"),
    (["--replicas", "abc"], "replicas"),
    (["--start-level", "-1"], "level"),
    (["--Omega", "0.7"], "no other attractor to escape to"),
    (["--from", "HL"], "the start 'HL' is not a stable orbit of duffing: Omega = 0.9 has 2 stable period-1 orbits (low, high)"),
    (["--to", "high"], "the destination 'high' is the start attractor"),
    (["--to", "saddle"], "the destination 'saddle' is not a stable orbit"),
])
def test_bad_input_is_one_line_and_exit_code_2(escape_rate, tmp_path, args, message):
    out = tmp_path / "rate.json"
    r = subprocess.run([escape_rate, "--replicas", "40", "--no-progress", f"--json={out}", *args],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and message in lines[0], r.stderr
    assert not out.exists()


def test_bad_arguments_raise_value_error(paper_model):
    with pytest.raises(ValueError, match="score"):
        escapade.rare_event_rate(paper_model, 0.003, score="energy", progress=False)
    with pytest.raises(ValueError, match="dt or steps_per_period"):
        escapade.rare_event_rate(paper_model, 0.003, dt=0.05, steps_per_period=64, progress=False)


def test_interrupt_writes_the_finished_runs(escape_rate, tmp_path):
    import signal

    out = tmp_path / "rate.json"
    p = subprocess.Popen([escape_rate, "--sigma", "0.0015", "--runs", "400", "--threads", "1", "--no-progress",
                          f"--json={out}"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    wait_until_working(p, tmp_path)  # the summary opens once the set-up is done and the runs start
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=120)
    assert p.returncode == 130, err
    record = json.loads(out.read_text())
    assert record["interrupted"] is True
    assert record["rate"]["runs"] < 400
