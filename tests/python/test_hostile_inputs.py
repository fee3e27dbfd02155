"""Hostile inputs that got through before (issue 28): a checkpoint is an output like the others,
damaged checkpoints and deep or odd JSON are refused, file inputs are read once and within bounds,
extreme parameters are refused at once, an unknown splitting rate is not written as 0, and the
Python API answers bad input with ValueError. Each refusal: exit 2, one line, nothing written."""
import json
import os
import pickle
import signal
import subprocess
import time
import warnings

import numpy as np
import pytest

import escapade
from conftest import built, wait_until_working

QUICK = ["--trials", "4", "--periods", "3", "--sigma", "0.001", "--no-progress"]
SLOW = ["--trials", "8", "--periods", "100000000", "--sigma", "0.001", "--no-progress"]


def run(args, cwd, timeout=120, **kw):
    return subprocess.run(args, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=timeout, **kw)


def refused(r, *words):
    """Exit 2 with one line on stderr naming each word."""
    assert r.returncode == 2, (r.returncode, r.stderr)
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and len(lines[0]) < 600, r.stderr
    for w in words:
        assert w in lines[0], (w, lines[0])


def interrupted_checkpoint(tmp_path):
    """escape_mc stopped part-way: the default checkpoint beside its summary (exit 130)."""
    p = subprocess.Popen([built("escape_mc"), *SLOW, "--checkpoint-every", "0.05"], cwd=tmp_path,
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    wait_until_working(p, tmp_path)
    checkpoint = tmp_path / "escape_mc_summary.json.checkpoint"
    while p.poll() is None and not checkpoint.exists():
        time.sleep(0.01)
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=60)
    assert p.returncode == 130, err
    return checkpoint


@pytest.mark.parametrize("command,outputs", [
    ("escape_mc", ["--json", "--csv"]),
    ("escape_rate", ["--json"]),
])
def test_the_checkpoint_may_not_name_another_output_or_any_existing_file(tmp_path, command, outputs):
    for option in outputs:
        target = tmp_path / f"out{option[2:]}"
        target.write_text("mine\n")
        args = [built(command), f"{option}={target}", f"--checkpoint={target}", "--no-progress"]
        refused(run(args, tmp_path), "--checkpoint", "same file")
        assert target.read_text() == "mine\n"
    mine = tmp_path / "notes.txt"
    mine.write_text("keep\n")
    refused(run([built(command), "--json=s.json", f"--checkpoint={mine}", "--no-progress"], tmp_path), "exists",
            "--resume")
    assert mine.read_text() == "keep\n"
    assert sorted(os.listdir(tmp_path)) == sorted(["notes.txt"] + [f"out{o[2:]}" for o in outputs])


def test_a_fresh_run_refuses_a_checkpoint_left_at_the_default_path(tmp_path):
    checkpoint = interrupted_checkpoint(tmp_path)
    held = checkpoint.read_bytes()
    refused(run([built("escape_mc"), *SLOW], tmp_path), "exists", f"--resume {checkpoint.name}")
    assert checkpoint.read_bytes() == held


def test_an_unwritable_checkpoint_folder_is_refused_before_the_work(tmp_path):
    # Before the set-up and the trials (which would take hours): at once, nothing written.
    r = run([built("escape_mc"), *SLOW, f"--checkpoint={tmp_path / 'absent' / 'c'}"], tmp_path, timeout=30)
    refused(r, "absent")
    r = run([built("escape_rate"), "--sigma", "0.001", "--runs", "1000", "--no-progress",
             f"--checkpoint={tmp_path / 'absent' / 'c'}"], tmp_path, timeout=30)
    refused(r, "absent")
    assert os.listdir(tmp_path) == []


def test_every_changed_byte_of_a_checkpoint_is_refused_or_resumes_to_the_same_run(tmp_path):
    checkpoint = interrupted_checkpoint(tmp_path)
    text = checkpoint.read_bytes()
    rng = np.random.default_rng(28)
    resumed = 0
    for k in range(12):
        damaged = bytearray(text)
        at = int(rng.integers(len(damaged)))
        damaged[at] ^= 1 << int(rng.integers(8))
        path = tmp_path / f"d{k}.ck"
        path.write_bytes(bytes(damaged))
        # --periods is the horizon the checkpoint names; a resume runs to it, so only the refusal is fast:
        # the accepted case is checked by the C++ fuzz test (a changed content is never accepted).
        r = run([built("escape_mc"), *SLOW, f"--resume={path}", f"--json=o{k}.json", f"--csv=o{k}.csv",
                 f"--checkpoint=c{k}.ck"], tmp_path, timeout=60)
        if r.returncode == 2:
            assert len(r.stderr.strip().splitlines()) == 1, r.stderr
            assert not (tmp_path / f"o{k}.json").exists()
        else:
            resumed += 1
    assert resumed == 0


def test_deep_json_is_refused_in_one_short_line(tmp_path):
    (tmp_path / "deep.json").write_text('{"checkpoint": "escape_mc", "settings": ' + "[" * 100000 + "]" * 100000 + "}")
    refused(run([built("escape_mc"), "--resume=deep.json"], tmp_path), "nested deeper")
    refused(run([built("escape_rate"), "--resume=deep.json"], tmp_path), "nested deeper")
    refused(run([built("frequency_response"), "--model=deep.json"], tmp_path), "nested deeper")
    (tmp_path / "long.json").write_text(json.dumps({"x" * 5000: 1.0}))
    refused(run([built("escape_mc"), "--model=long.json"], tmp_path), "is not a parameter")


def test_model_files_are_read_once_whole_and_complete(tmp_path):
    r = run([built("escape_mc"), *QUICK, "--Omega", "0.91", "--json=m.json", "--csv=m.csv"], tmp_path)
    assert r.returncode == 0, r.stderr
    model = (tmp_path / "m.json").read_text()
    # A pipe (as --model <(cat m.json) passes one) is read once.
    read, write = os.pipe()
    os.write(write, model.encode())
    os.close(write)
    r = run([built("frequency_response"), f"--model=/dev/fd/{read}", "--csv=f.csv", "--json=f.json"], tmp_path,
            pass_fds=(read,))
    os.close(read)
    assert r.returncode in (0, 3), r.stderr
    assert json.loads((tmp_path / "f.json").read_text())["model"]["Omega"] == pytest.approx(0.91)
    for name, text, word in [("empty.json", "{}", "lacks eta"), ("nul.json", model + "\0", "NUL"),
                             ("twice.json", '{"eta": 0.009, "eta": 0.5}', "twice")]:
        (tmp_path / name).write_text(text)
        refused(run([built("escape_mc"), f"--model={name}", "--json=x.json", "--csv=x.csv"], tmp_path), word)
    refused(run([built("escape_mc"), "--model=/dev/zero"], tmp_path), "not a regular file")
    os.mkfifo(tmp_path / "fifo")  # no one writes to it: an answer within the wait, not a hang
    refused(run([built("escape_mc"), "--model=fifo"], tmp_path, timeout=60), "no data")
    refused(run([built("escape_mc"), "--resume=fifo", "--json=y.json", "--csv=y.csv"], tmp_path, timeout=60), "no data")
    assert not (tmp_path / "x.json").exists() and not (tmp_path / "y.json").exists()


@pytest.mark.parametrize("args,words", [
    (["--dt", "1e-300"], "2^20 steps"),
    (["--dt", "1e-9"], "2^20 steps"),
    (["--steps-per-period", "2000000"], "steps per period"),
    (["--trials", "2147483648"], "at most 4194304"),
    (["--threads", "4096"], "threads"),
    (["--seed", "18446744073709551616"], "at most 18446744073709551615"),
    (["--periods", "+3"], "decimal integer"),
    (["--resume", ""], "file path"),
    (["--alpha", "1e308"], "too stiff"),
    (["--fn", "1e308", "--frequency-hz", "18"], "too stiff"),
    (["--system", "helmholtz", "--alpha", "-1"], "alpha must be positive"),
    (["--system", "duffing_bandpass", "--bandwidth", "0"], "bandwidth must be positive"),
    (["--system", "duffing_ou", "--tau_c", "1e-300"], "too stiff"),
    (["--system", "duffing_ou", "--tau_c", "0"], "tau_c must be positive"),
    # Inside validate_model's bound but not the set-up's: its capture checks would run for hours.
    (["--system", "duffing_bandpass", "--bandwidth", "1e5"], "too stiff for the set-up"),
])
def test_values_no_run_can_use_are_refused_at_once(tmp_path, args, words):
    refused(run([built("escape_mc"), *args, "--no-progress"], tmp_path, timeout=30), words)
    assert os.listdir(tmp_path) == []


def test_quasipotential_out_and_basins_prefix_need_a_path(tmp_path):
    refused(run([built("quasipotential"), "--out", ""], tmp_path), "file path")
    refused(run([built("basins"), "--out-prefix", ""], tmp_path), "file path")
    assert os.listdir(tmp_path) == []


def test_an_unknown_splitting_rate_is_null_with_its_reason_and_exit_3(tmp_path):
    r = run([built("escape_rate"), "--sigma", "0.002", "--runs", "2", "--max-iterations", "2", "--no-progress",
             "--json=r.json"], tmp_path)
    assert r.returncode == 3, r.stderr
    record = json.loads((tmp_path / "r.json").read_text())
    assert record["rate"]["value"] is None and record["probability"]["value"] is None
    assert all(x["truncated"] for x in record["runs"]) and "max_iterations" in record["warnings"][0]
    assert "unknown" in r.stdout and "warning" in r.stderr
    assert escapade.load(tmp_path / "r.json").relative_error != escapade.load(tmp_path / "r.json").relative_error
    assert "undefined" in repr(escapade.load(tmp_path / "r.json"))
    one = run([built("escape_rate"), "--sigma", "0.004", "--runs", "1", "--no-progress", "--json=one.json"], tmp_path)
    assert one.returncode == 0, one.stderr
    record = json.loads((tmp_path / "one.json").read_text())
    assert record["rate"]["standard_error"] is None and "one run" in record["warnings"][0]
    # The quadratic form at the saddle is labelled as what it is (it is many times U), not as U/sigma^2.
    assert "U/sigma^2 about" not in one.stdout and "not U" in one.stdout


def test_a_nohup_run_survives_a_hang_up(tmp_path):
    p = subprocess.Popen([built("escape_mc"), *SLOW], cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         text=True, preexec_fn=lambda: signal.signal(signal.SIGHUP, signal.SIG_IGN))
    wait_until_working(p, tmp_path)
    p.send_signal(signal.SIGHUP)  # ignored, as nohup set it
    p.send_signal(signal.SIGINT)  # signals arrive in order: the run is alive to catch this one
    _, err = p.communicate(timeout=60)
    assert p.returncode == 130, err


@pytest.mark.parametrize("protocol", range(pickle.HIGHEST_PROTOCOL + 1))
def test_models_and_results_pickle_on_every_protocol(protocol):
    for model in (escapade.Duffing(eta=0.01), escapade.DuffingOU(tau_c=0.5), escapade.DuffingBandpass(bandwidth=0.3),
                  escapade.Helmholtz(F=0.04)):
        again = pickle.loads(pickle.dumps(model, protocol=protocol))
        assert type(again) is type(model) and again == model
    fit = escapade.barrier_fit([0.002, 0.003], [1e-9, 1e-5], events=[30, 60])
    again = pickle.loads(pickle.dumps(fit, protocol=protocol))
    assert type(again) is type(fit) and again.keys() == fit.keys() and repr(again) == repr(fit)
    np.testing.assert_array_equal(again["sigma_window"], fit["sigma_window"])


def test_load_answers_hostile_files_with_value_error(tmp_path):
    os.mkfifo(tmp_path / "f.json")
    (tmp_path / "deep.json").write_text("[" * 100000 + "]" * 100000)
    (tmp_path / "binary.json").write_bytes(b"\xff\xfe\x00garbage")
    (tmp_path / "outline.json").write_text('{"statistics": 1, "problem": 2}')
    for name in ("f.json", "deep.json", "binary.json", "outline.json"):
        with pytest.raises(ValueError):
            escapade.load(tmp_path / name)
    # A CSV is found with its summary though an unrelated deep JSON lies in the same folder.
    r = run([built("escape_mc"), *QUICK, "--json=s.json", "--csv=t.csv"], tmp_path)
    assert r.returncode == 0, r.stderr
    loaded = escapade.load(tmp_path / "t.csv")
    assert loaded["statistics"]["trials"] == 4 and loaded["problem"] is not None


def test_plot_answers_a_bad_out_in_one_line(tmp_path):
    import sys

    r = run([built("escape_mc"), *QUICK, "--json=s.json", "--csv=t.csv"], tmp_path)
    assert r.returncode == 0, r.stderr
    for out in ("missing/p.png", "p.txt", "s.json", "."):
        p = run([sys.executable, "-m", "escapade", "plot", "s.json", "--out", out], tmp_path)
        assert p.returncode == 2, (out, p.stderr)
        assert "Traceback" not in p.stderr and len(p.stderr.strip().splitlines()) == 1, p.stderr
    assert json.loads((tmp_path / "s.json").read_text())["statistics"]["trials"] == 4


def test_escape_statistics_says_what_is_wrong_with_its_lists():
    for outcome, periods, words in [([], [], "at least one trial"), (None, [1], "list or array"),
                                    (["escaped"], ["x"], "whole number"), (["escaped"], [1.5], "whole number"),
                                    ([3], [1], "an outcome is"), (["escaped", "censored"], [1], "same length")]:
        with pytest.raises(ValueError, match=words):
            escapade.escape_statistics(outcome, periods, tail_start=0)
    s = escapade.escape_statistics(["escaped", "censored"], [3, 10], tail_start=0)
    assert s["escaped"] == 1 and s["censored"] == 1


def test_barrier_fit_warns_where_the_asymptotics_cannot_hold():
    # U = 4.2e-5 from rates at sigma 0.004 to 0.006: U/sigma^2 from 1.2 to 2.6, as the window.
    sigma = np.array([0.004, 0.005, 0.006])
    rate = np.exp(-2.0 - 4.2e-5 / sigma**2)
    with pytest.warns(UserWarning, match=r"U/sigma\^2 over the window is 1.17 to 2.6"):
        fit = escapade.barrier_fit(sigma, rate, events=[100, 100, 100])
    assert fit["difficulty_window"][0] == pytest.approx(4.2e-5 / 0.006**2, rel=1e-6)
    assert "warning" in repr(fit) and "U = 4.2e-05" in repr(fit)
    small = np.array([0.0015, 0.002, 0.0025])  # U/sigma^2 from 6.7 to 18.7: no warning
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        quiet = escapade.barrier_fit(small, np.exp(-2.0 - 4.2e-5 / small**2), events=[100, 100, 100])
    assert quiet["warning"] is None
    with pytest.raises(ValueError, match="must be a finite number"):
        escapade.barrier_fit([0.004, float("nan")], [1e-3, 1e-4], events=[1, 1])


def test_a_model_too_stiff_for_the_set_up_is_refused_before_it(tmp_path):
    # Band-pass noise of bandwidth 1e5 needs 2.8e5 RK4 steps a period: the capture checks alone would
    # take hours without polling for a signal; every entry point refuses it at once.
    refused(run([built("basins"), "--system", "duffing_bandpass", "--bandwidth", "1e5", "--no-progress"], tmp_path,
                timeout=30), "too stiff for the set-up")
    refused(run([built("escape_rate"), "--system", "duffing_bandpass", "--bandwidth", "1e5", "--no-progress"], tmp_path,
                timeout=30), "too stiff for the set-up")
    with pytest.raises(ValueError, match="too stiff for the set-up"):
        escapade.basins(escapade.DuffingBandpass(bandwidth=1e5), nx=3, nv=3)
    assert os.listdir(tmp_path) == []
