"""escape_mc's checkpoints: a run killed (SIGKILL) at any moment, a checkpoint write included, and
resumed gives per-trial results identical to the bit to an uninterrupted run; SIGTERM ends as
Ctrl-C does (final checkpoint, outputs marked interrupted, exit 143); a checkpoint of other
settings or another version is refused."""
import json
import os
import signal
import subprocess
import time

import pytest

ARGS = ["--sigma", "0.0020", "--trials", "48", "--periods", "200000", "--seed", "3", "--no-progress"]


def rows(path):
    """The per-trial rows (the comment lines name the run's own time)."""
    return [line for line in path.read_text().splitlines() if line and not line.startswith("#")]


@pytest.fixture(scope="module")
def reference(escape_mc, tmp_path_factory):
    d = tmp_path_factory.mktemp("reference")
    t0 = time.perf_counter()
    subprocess.run([escape_mc, *ARGS, f"--csv={d / 't.csv'}", f"--json={d / 's.json'}"], check=True,
                   stdout=subprocess.DEVNULL)
    seconds = time.perf_counter() - t0
    return rows(d / "t.csv"), json.loads((d / "s.json").read_text()), seconds


def start(escape_mc, d, *extra):
    return subprocess.Popen([escape_mc, *ARGS, f"--csv={d / 't.csv'}", f"--json={d / 's.json'}", *extra],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def temporaries(d):
    return [p.name for p in d.iterdir() if ".tmp-" in p.name]


def mid_run(p, d, timeout=600):
    """Waits for the event a stop test needs: a checkpoint (written every few hundredths of a second)
    holding trials still to run, however loaded the machine (most trials end together, censored at
    the horizon, so one finished early is not to be waited for)."""
    deadline = time.monotonic() + timeout
    checkpoint = d / "s.json.checkpoint"
    while p.poll() is None and time.monotonic() < deadline:
        try:
            c = json.loads(checkpoint.read_text())
            if c["pending"]:
                return
        except (OSError, ValueError, KeyError):
            pass  # not written yet (a checkpoint is written whole: a read sees the old or the new)
        time.sleep(0.01)
    pytest.fail("the run ended, or ran past the timeout, before a checkpoint held trials still to run")


def resume(escape_mc, d, extra=()):
    return subprocess.run([escape_mc, *ARGS, f"--csv={d / 't.csv'}", f"--json={d / 's.json'}",
                           f"--resume={d / 's.json.checkpoint'}", *extra],
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


@pytest.mark.parametrize("fraction", [0.0, 0.5])
def test_killed_and_resumed_is_the_uninterrupted_run(escape_mc, reference, tmp_path, fraction):
    want, summary, seconds = reference
    every = max(0.05, seconds / 20)
    p = start(escape_mc, tmp_path, f"--checkpoint-every={every}")
    # Once the first checkpoint is there (after the set-up), kill at the given fraction of the run.
    while not (tmp_path / "s.json.checkpoint").exists() and p.poll() is None:
        time.sleep(0.01)
    time.sleep(fraction * seconds)
    p.send_signal(signal.SIGKILL)
    p.wait()
    assert (tmp_path / "s.json.checkpoint").exists(), "the run ended before the kill"
    assert not (tmp_path / "t.csv").exists()  # the outputs appear only when complete
    r = resume(escape_mc, tmp_path)
    assert r.returncode == 0, r.stderr
    assert rows(tmp_path / "t.csv") == want
    got = json.loads((tmp_path / "s.json").read_text())
    assert got["statistics"] == summary["statistics"]
    assert not (tmp_path / "s.json.checkpoint").exists()  # done: the outputs hold it all
    assert temporaries(tmp_path) == []


def test_killed_during_a_checkpoint_write(escape_mc, reference, tmp_path):
    """SIGKILL while the checkpoint's temporary exists: the last whole checkpoint resumes, and the
    next run removes the dead run's temporary."""
    want, _, seconds = reference
    p = start(escape_mc, tmp_path, "--checkpoint-every=0.02")
    deadline = time.monotonic() + 10 * seconds + 30
    caught = False
    while time.monotonic() < deadline and p.poll() is None:
        if any(n.startswith(".s.json.checkpoint.tmp-") for n in os.listdir(tmp_path)):
            p.send_signal(signal.SIGKILL)
            caught = True
            break
    p.wait()
    assert caught, "never saw a checkpoint being written"
    if (tmp_path / "s.json.checkpoint").exists():
        r = resume(escape_mc, tmp_path)
    else:  # killed during the first write: nothing to resume, the run starts again
        r = subprocess.run([escape_mc, *ARGS, f"--csv={tmp_path / 't.csv'}", f"--json={tmp_path / 's.json'}"],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert r.returncode == 0, r.stderr
    assert rows(tmp_path / "t.csv") == want
    assert temporaries(tmp_path) == []


def test_sigterm_checkpoints_marks_interrupted_and_exits_143(escape_mc, reference, tmp_path):
    want, _, seconds = reference
    p = start(escape_mc, tmp_path, f"--checkpoint-every={max(0.02, seconds / 40)}")
    mid_run(p, tmp_path)
    p.send_signal(signal.SIGTERM)
    out, err = p.communicate(timeout=60)
    assert p.returncode == 143, err
    summary = json.loads((tmp_path / "s.json").read_text())
    assert summary["interrupted"] is True
    assert temporaries(tmp_path) == []
    r = resume(escape_mc, tmp_path)
    assert r.returncode == 0, r.stderr
    assert rows(tmp_path / "t.csv") == want


def test_a_checkpoint_of_other_settings_or_version_is_refused(escape_mc, reference, tmp_path):
    _, _, seconds = reference
    p = start(escape_mc, tmp_path, f"--checkpoint-every={max(0.02, seconds / 40)}")
    mid_run(p, tmp_path)
    p.send_signal(signal.SIGINT)
    p.communicate(timeout=60)
    checkpoint = tmp_path / "s.json.checkpoint"
    assert checkpoint.exists()
    other = subprocess.run([escape_mc, *ARGS, "--sigma=0.0021", f"--csv={tmp_path / 'o.csv'}",
                            f"--json={tmp_path / 'o.json'}", f"--resume={checkpoint}"],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert other.returncode == 2
    assert "sigma" in other.stderr and len(other.stderr.strip().splitlines()) == 1, other.stderr
    ball = subprocess.run([escape_mc, *ARGS, "--capture-radius=0.05", f"--csv={tmp_path / 'o.csv'}",
                           f"--json={tmp_path / 'o.json'}", f"--resume={checkpoint}"],
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert ball.returncode == 2
    assert "capture_radius" in ball.stderr and len(ball.stderr.strip().splitlines()) == 1, ball.stderr
    record = json.loads(checkpoint.read_text())
    record["version"] = "0.0.0-other"
    (tmp_path / "old.checkpoint").write_text(json.dumps(record))
    old = subprocess.run([escape_mc, *ARGS, f"--csv={tmp_path / 'o.csv'}", f"--json={tmp_path / 'o.json'}",
                          f"--resume={tmp_path / 'old.checkpoint'}"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert old.returncode == 2
    assert "version" in old.stderr and len(old.stderr.strip().splitlines()) == 1, old.stderr
    assert not (tmp_path / "o.csv").exists() and not (tmp_path / "o.json").exists()
