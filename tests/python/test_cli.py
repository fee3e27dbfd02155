"""escape_mc as a user meets it: help, one-line errors with exit code 2 and no files left behind,
outputs that carry their settings and agree with the Python binding, and a clean interrupt."""
import csv
import json
import signal
import subprocess
import time

import numpy as np
import pytest

import escapade
from conftest import wait_until_working

SMALL = ["--sigma", "0.018", "--trials", "20", "--periods", "60", "--dt", "1e-3", "--seed", "4", "--no-progress"]


def run(escape_mc, tmp_path, *args):
    out = [f"--csv={tmp_path / 'trials.csv'}", f"--json={tmp_path / 'summary.json'}"]
    return subprocess.run([escape_mc, *out, *args], capture_output=True, text=True, timeout=300)


def test_help_lists_every_parameter(escape_mc):
    r = subprocess.run([escape_mc, "--help"], capture_output=True, text=True)
    assert r.returncode == 0
    for option in ("--eta", "--alpha", "--beta", "--forcing", "--Omega", "--sigma", "--trials", "--periods",
                   "--dt", "--seed", "--threads", "--start", "--csv", "--json"):
        assert option in r.stdout


@pytest.mark.parametrize("args, message", [
    (["--sigma", "-0.001"], "sigma"),
    (["--sigma", "nan"], "sigma"),
    (["--trials", "0"], "trials"),
    (["--dt", "100"], "dt"),
    (["--Omega", "0.7"], "no other attractor to escape to"),
    (["--from", "HL"], "the start 'HL' is not a stable orbit of duffing: Omega = 0.9 has 2 stable period-1 orbits (low, high)"),
    (["--to", "high"], "the destination 'high' is the start attractor"),
    (["--to", "saddle"], "the destination 'saddle' is not a stable orbit"),
    (["--start", "middle"], "start"),
    (["--sigma", "abc"], "sigma"),
])
def test_bad_input_is_one_line_and_exit_code_2(escape_mc, tmp_path, args, message):
    r = run(escape_mc, tmp_path, *SMALL, *args)
    assert r.returncode == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("escape_mc: error:") and message in lines[0]
    assert list(tmp_path.iterdir()) == []


def test_unwritable_path_fails_before_the_run(escape_mc, tmp_path):
    r = subprocess.run([escape_mc, *SMALL, f"--csv={tmp_path / 'missing' / 'x.csv'}", f"--json={tmp_path / 's.json'}"],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and "cannot write" in r.stderr
    assert list(tmp_path.iterdir()) == []


def test_outputs_carry_their_settings_and_agree_with_the_binding(escape_mc, tmp_path):
    r = run(escape_mc, tmp_path, *SMALL)
    assert r.returncode == 0, r.stderr
    assert "median escape period" in r.stdout and "escape rate" in r.stdout
    summary = json.loads((tmp_path / "summary.json").read_text())
    settings = summary["settings"]
    assert settings["seed"] == 4 and settings["version"] == escapade.__version__
    assert settings["scheme"] == "ou-strang" and settings["sigma"] == 0.018  # the default scheme, at --dt's grid
    assert settings["dt_eff"] == pytest.approx(settings["period"] / settings["steps_per_period"], rel=1e-15)
    stats = summary["statistics"]
    assert stats["escaped"] + stats["censored"] + stats["diverged"] == 20

    text = (tmp_path / "trials.csv").read_text().splitlines()
    assert text[0].startswith("# escape_mc trials; settings: ")
    assert json.loads(text[0].split("settings: ", 1)[1]) == settings
    rows = list(csv.DictReader(line for line in text if not line.startswith("#")))
    assert len(rows) == 20

    py = escapade.run_ensemble(escapade.Duffing(), sigma=0.018, trials=20, periods=60, dt=1e-3, seed=4)["trials"]
    np.testing.assert_array_equal([int(row["periods"]) for row in rows], py["periods"])
    np.testing.assert_array_equal([row["outcome"] for row in rows], py["outcome"])
    assert stats["escaped"] == int((py["outcome"] == "escaped").sum())


def test_interrupt_writes_what_was_done(escape_mc, tmp_path):
    p = subprocess.Popen([escape_mc, f"--csv={tmp_path / 'trials.csv'}", f"--json={tmp_path / 'summary.json'}",
                          "--sigma", "0.001", "--trials", "16", "--periods", "100000000", "--no-progress"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    wait_until_working(p, tmp_path)  # the trials run (a stopped trial has run at least a period)
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=60)
    assert p.returncode == 130, err
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["interrupted"] is True
    assert 0 < summary["statistics"]["censored"] == 16
    periods = [int(line.split(",")[2]) for line in (tmp_path / "trials.csv").read_text().splitlines()
               if line and line[0].isdigit()]
    assert len(periods) == 16 and 0 < max(periods) < 100000000  # censored where they stopped


def test_a_batch_log_gets_progress_lines(escape_mc, tmp_path):
    """stderr a file (a batch job's log): a progress line every --progress-every seconds, each with
    the share done, rising; the test reads the lines as they come and stops the run after three."""
    log = tmp_path / "log.txt"
    with open(log, "w") as err:
        p = subprocess.Popen([escape_mc, f"--csv={tmp_path / 't.csv'}", f"--json={tmp_path / 's.json'}", "--sigma",
                              "0.001", "--trials", "4", "--periods", "2000000", "--progress-every", "0.2"],
                             stdout=subprocess.DEVNULL, stderr=err)
        deadline = time.monotonic() + 600
        while p.poll() is None and time.monotonic() < deadline and log.read_text().count("% done") < 3:
            time.sleep(0.05)
        p.send_signal(signal.SIGINT)
        p.wait(timeout=60)
    lines = [line for line in log.read_text().splitlines() if "% done" in line]
    assert len(lines) >= 3, log.read_text()
    shares = [float(line.split(": ")[1].split("%")[0]) for line in lines]
    assert all(line.startswith("escape_mc: ") and "s elapsed" in line for line in lines)
    assert shares == sorted(shares) and shares[-1] < 100
    # --no-progress: none.
    quiet = run(escape_mc, tmp_path, *SMALL)
    assert quiet.returncode == 0 and "% done" not in quiet.stderr


def test_model_options_take_hyphens_like_every_option(escape_mc, tmp_path):
    r = run(escape_mc, tmp_path, "--system", "duffing_ou", "--tau-c", "0.25", *SMALL)
    assert r.returncode == 0, r.stderr
    assert json.loads((tmp_path / "summary.json").read_text())["settings"]["model"]["tau_c"] == 0.25
    r = run(escape_mc, tmp_path, "--system", "duffing_ou", "--tau_c", "0.5", *SMALL)
    assert r.returncode == 0, r.stderr
