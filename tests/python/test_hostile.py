"""A careless or hostile user, class by class (issue 13): bad values get one line naming the
option and exit 2; outputs never clobber an input, a symlink, a FIFO or each other; a caught
signal leaves no temporary file; a killed run's stale temporary is cleaned by the next one;
undefined statistics are written as undefined."""
import json
import math
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

import escapade

from conftest import built, wait_until_working

COMMANDS = ["escape_mc", "frequency_response", "basins", "quasipotential"]


def run(args, cwd=None, timeout=120):
    return subprocess.run(args, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=timeout)


def one_error_line(r, *words):
    lines = r.stderr.strip().splitlines()
    assert r.returncode == 2, (r.returncode, r.stderr)
    assert len(lines) == 1, r.stderr
    for w in words:
        assert w in lines[0], (w, lines[0])


@pytest.mark.parametrize("option,value,words", [
    ("--sigma", "", ["--sigma", "empty"]),
    ("--sigma", "0x10", ["--sigma", "decimal"]),
    ("--sigma", "nan", ["--sigma", "finite"]),
    ("--capture-radius", "inf", ["--capture-radius", "finite"]),
    ("--fn", "nan", ["--fn", "finite"]),
    ("--seed", "-1", ["--seed", "decimal integer"]),
    ("--trials", "1e3", ["--trials", "decimal integer"]),
    ("--threads", "100000", ["threads", "256"]),
    ("--Omega", "1e400", ["--Omega", "finite"]),
])
def test_bad_values_get_one_line_naming_the_option(tmp_path, option, value, words):
    r = run([built("escape_mc"), option, value, "--json", "s.json", "--csv", "t.csv"], cwd=tmp_path)
    one_error_line(r, *words)
    assert sorted(os.listdir(tmp_path)) == []


def test_integers_are_decimal(tmp_path):
    """--periods 010 is ten periods, not eight (octal)."""
    r = run([built("escape_mc"), "--periods", "010", "--trials", "2", "--sigma", "0.001", "--no-progress",
             "--json", "s.json", "--csv", "t.csv"], cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert json.loads((tmp_path / "s.json").read_text())["settings"]["periods"] == 10


def test_a_long_value_is_cut_in_the_message(tmp_path):
    r = run([built("escape_mc"), "--sigma", "9" * 100000 + "x"], cwd=tmp_path)
    one_error_line(r, "--sigma")
    assert len(r.stderr) < 300


@pytest.mark.parametrize("command,first,second", [
    ("escape_mc", "--csv", "--json"), ("frequency_response", "--csv", "--json")])
def test_two_outputs_with_one_path_are_refused_and_nothing_is_touched(tmp_path, command, first, second):
    (tmp_path / "same.out").write_text("precious\n")
    r = run([built(command), first, "same.out", second, "same.out"], cwd=tmp_path)
    one_error_line(r, "same.out")
    assert (tmp_path / "same.out").read_text() == "precious\n"


def test_an_output_equal_to_an_input_is_refused(tmp_path):
    sweep = tmp_path / "in.csv"
    sweep.write_text("f_hz,amplitude,branch\n17,0.9,high\n18,1.0,high\n19,0.1,low\n")
    before = sweep.read_text()
    r = run([built("sysid"), "in.csv", "--json", "in.csv"], cwd=tmp_path)
    one_error_line(r, "in.csv")
    assert sweep.read_text() == before
    model = tmp_path / "m.json"
    model.write_text(json.dumps({"eta": 0.009}))
    r = run([built("escape_mc"), "--model", "m.json", "--json", "m.json", "--csv", "t.csv"], cwd=tmp_path)
    one_error_line(r, "m.json")
    assert json.loads(model.read_text()) == {"eta": 0.009}


@pytest.mark.parametrize("kind", ["symlink", "fifo", "directory"])
def test_a_non_regular_output_is_refused(tmp_path, kind):
    target = tmp_path / "target"
    target.write_text("keep\n")
    out = tmp_path / "out.json"
    if kind == "symlink":
        out.symlink_to(target)
    elif kind == "fifo":
        os.mkfifo(out)
    else:
        out.mkdir()
    sweep = tmp_path / "in.csv"
    sweep.write_text("f_hz,amplitude,branch\n17,0.9,high\n18,1.0,high\n19,0.1,low\n")
    for command, option in [("escape_mc", "--json"), ("frequency_response", "--json"), ("sysid", "--json")]:
        args = [built(command), option, str(out)] + ([str(sweep)] if command == "sysid" else [])
        r = run(args, cwd=tmp_path, timeout=20)
        assert r.returncode == 2, (command, r.stderr)
        assert "out.json" in r.stderr and len(r.stderr.strip().splitlines()) == 1, r.stderr
    assert target.read_text() == "keep\n"
    assert (kind == "symlink") == out.is_symlink()


def slow_args(command):
    """Each command at a size it needs several seconds for."""
    return {
        "escape_mc": ["--sigma", "0.001", "--trials", "64", "--periods", "100000000", "--no-progress"],
        "basins": ["--nx", "3001", "--nv", "3001", "--max-periods", "100000", "--no-progress", "--out-prefix", "b"],
        "frequency_response": ["--steps-per-period", "400000", "--csv", "f.csv", "--json", "f.json"],
        "quasipotential": ["--grid", "4096", "--steps-per-period", "4096", "--no-progress", "--out", "q"],
    }[command]


@pytest.mark.parametrize("command", COMMANDS)
@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM, signal.SIGHUP])
def test_a_caught_signal_leaves_no_temporary_and_ends_with_128_plus_it(tmp_path, command, sig):
    p = subprocess.Popen([built(command), *slow_args(command)], cwd=tmp_path, stdout=subprocess.DEVNULL,
                         stderr=subprocess.PIPE, text=True)
    wait_until_working(p, tmp_path)  # its outputs open: the signal meets the work, not the set-up
    p.send_signal(sig)
    _, err = p.communicate(timeout=60)
    # 128 + the signal by exit (escape_mc, after writing what was done) or by the signal itself
    # (the default action, raised again once the temporaries are gone: the shell sees 128 + it).
    assert p.returncode in (128 + sig, -sig), (p.returncode, err)
    assert [n for n in os.listdir(tmp_path) if ".tmp-" in n] == []


def test_a_killed_runs_stale_temporary_is_cleaned_by_the_next(tmp_path):
    # A dead process's temporary: a PID that cannot be running (beyond pid_max).
    stale = tmp_path / ".s.json.tmp-4999999"
    stale.write_text("{half")
    r = run([built("escape_mc"), "--trials", "2", "--periods", "3", "--sigma", "0.001", "--no-progress",
             "--json", "s.json", "--csv", "t.csv"], cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert not stale.exists()


def test_an_undefined_rate_is_written_as_undefined(tmp_path):
    """sigma = 0.05: every trial diverges, none is at risk after the tail start."""
    r = run([built("escape_mc"), "--sigma", "0.05", "--trials", "16", "--periods", "200", "--no-progress",
             "--json", "s.json", "--csv", "t.csv"], cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert "nan" not in r.stdout.lower()
    summary = json.loads((tmp_path / "s.json").read_text())
    rate = summary["statistics"]["escape_rate"]
    # Every trial ended before the tail start (its default: the 96th period here).
    t = np.loadtxt(tmp_path / "t.csv", delimiter=",", comments="#", skiprows=3, usecols=2)
    assert np.all(t < rate["tail_start"])
    assert rate["exposure"] == 0 and rate["rate_per_period"] is None and rate["upper"] is None
    assert rate["undefined"] == f"no trial at risk after period {rate['tail_start']:.0f}"
    assert "escape rate undefined: no trial at risk" in r.stdout


def test_python_refuses_a_nan_model_and_a_zero_step():
    with pytest.raises(ValueError, match="eta"):
        escapade.Duffing(eta=float("nan"))
    with pytest.raises(ValueError, match="steps"):
        escapade.frequency_response(escapade.Duffing(), steps_per_period=0)
    with pytest.raises(ValueError, match="threads"):
        escapade.run_ensemble(escapade.Duffing(), 0.01, trials=2, periods=2, threads=100000)


def test_model_reads_every_outputs_model_and_refuses_trailing_content(tmp_path):
    r = run([built("escape_mc"), "--trials", "2", "--periods", "3", "--sigma", "0.001", "--no-progress", "--Omega",
             "0.91", "--json", "s.json", "--csv", "t.csv"], cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    again = run([built("frequency_response"), "--model", "s.json", "--csv", "f.csv", "--json", "f.json"], cwd=tmp_path)
    assert again.returncode in (0, 3), again.stderr
    assert json.loads((tmp_path / "f.json").read_text())["model"]["Omega"] == pytest.approx(0.91)
    (tmp_path / "two.json").write_text('{"eta": 0.009} {"eta": 1}')
    one_error_line(run([built("escape_mc"), "--model", "two.json"], cwd=tmp_path), "two.json")
    (tmp_path / "word.json").write_text('{"Omega": "fast"}')
    one_error_line(run([built("escape_mc"), "--model", "word.json"], cwd=tmp_path), "Omega")


def test_a_duplicate_column_is_refused_in_sysid_and_python(tmp_path):
    bad = tmp_path / "dup.csv"
    bad.write_text("f_hz,amplitude,branch,amplitude,amplitude\n17.0,0.9,high,1,2\n18,1,high,1,2\n19,0.1,low,1,1\n")
    one_error_line(run([built("sysid"), str(bad), "--json", str(tmp_path / "o.json")]), "amplitude")
    with pytest.raises(ValueError, match="amplitude"):
        escapade.read_sweep(str(bad))
