"""escape_mc_mpi, basins_mpi and escape_rate_mpi (the MPI build, when MPI is there): the same seed
gives the per-trial CSV and the statistics of the serial escape_mc to the bit for 1, 2 and 3
processes, with checkpoint rounds and across a resume with another process count, the serial
basins' labels, and the serial escape_rate's runs and rate, also across a resume; an error reaches
the user as one line."""
import json
import os
import pathlib
import shutil
import signal
import subprocess
import time

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
MPI_BUILD = ROOT / "build" / "escape_mc_mpi"
MPIRUN = shutil.which("mpirun")
pytestmark = pytest.mark.skipif(not (MPI_BUILD.exists() and MPIRUN),
                                reason="no MPI build (scripts/setup.sh --mpi installs OpenMPI; build/escape_mc_mpi)")

# Enough work that every process takes trials; escapes from period 1 to the horizon.
ARGS = ["--sigma", "0.0035", "--trials", "96", "--periods", "4000", "--seed", "11", "--no-progress"]


def mpirun(n, *args, command=MPI_BUILD, **kw):
    env = dict(os.environ, OMP_NUM_THREADS="1", OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1")
    return subprocess.Popen([MPIRUN, "--oversubscribe", "-n", str(n), str(command), *args], env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **kw)


def mid_run(p, checkpoint, holds, timeout=600):
    """Waits for the event a stop test needs: the checkpoint (written whole, every fraction of a
    second) shows the run part-way, however loaded the machine."""
    deadline = time.monotonic() + timeout
    while p.poll() is None and time.monotonic() < deadline:
        try:
            if holds(json.loads(checkpoint.read_text())):
                return
        except (OSError, ValueError, KeyError):
            pass
        time.sleep(0.01)
    pytest.fail("the run ended, or ran past the timeout, before its checkpoint showed it part-way")


def rows(path):
    return [line for line in path.read_text().splitlines() if line and not line.startswith("#")]


@pytest.fixture(scope="module")
def serial(escape_mc, tmp_path_factory):
    d = tmp_path_factory.mktemp("serial")
    subprocess.run([escape_mc, *ARGS, f"--csv={d / 't.csv'}", f"--json={d / 's.json'}"], check=True,
                   stdout=subprocess.DEVNULL)
    return rows(d / "t.csv"), json.loads((d / "s.json").read_text())


@pytest.mark.parametrize("n", [1, 2, 3])
def test_any_process_count_gives_the_serial_run(serial, tmp_path, n):
    want, summary = serial
    p = mpirun(n, *ARGS, f"--csv={tmp_path / 't.csv'}", f"--json={tmp_path / 's.json'}", "--checkpoint-every=0.05")
    out, err = p.communicate(timeout=300)
    assert p.returncode == 0, err
    assert rows(tmp_path / "t.csv") == want
    got = json.loads((tmp_path / "s.json").read_text())
    assert got["statistics"] == summary["statistics"]
    assert got["distributed"]["processes"] == n
    assert sum(got["distributed"]["work_items_per_process"]) >= 96


def test_stopped_with_two_and_resumed_with_three(serial, tmp_path):
    want, _ = serial
    slow = ["--sigma", "0.0015", "--trials", "24", "--periods", "200000", "--seed", "11", "--no-progress"]
    ref = tmp_path / "ref"
    ref.mkdir()
    p = mpirun(2, *slow, f"--csv={ref / 't.csv'}", f"--json={ref / 's.json'}")
    t0 = time.perf_counter()
    assert p.wait(timeout=600) == 0
    seconds = time.perf_counter() - t0
    p = mpirun(2, *slow, f"--csv={tmp_path / 't.csv'}", f"--json={tmp_path / 's.json'}",
               f"--checkpoint-every={max(0.05, seconds / 40)}")
    mid_run(p, tmp_path / "s.json.checkpoint", lambda c: c["pending"])  # trials end together, at the horizon
    p.send_signal(signal.SIGINT)  # mpirun passes it on to every process
    p.communicate(timeout=120)
    assert (tmp_path / "s.json.checkpoint").exists()
    assert json.loads((tmp_path / "s.json").read_text())["interrupted"] is True
    p = mpirun(3, *slow, f"--csv={tmp_path / 't.csv'}", f"--json={tmp_path / 's.json'}",
               f"--resume={tmp_path / 's.json.checkpoint'}")
    out, err = p.communicate(timeout=600)
    assert p.returncode == 0, err
    assert rows(tmp_path / "t.csv") == rows(ref / "t.csv")


def test_an_error_is_one_line_and_a_nonzero_exit(tmp_path):
    p = mpirun(3, "--sigma", "nan", "--trials", "8", f"--csv={tmp_path / 't.csv'}", f"--json={tmp_path / 's.json'}")
    out, err = p.communicate(timeout=120)
    assert p.returncode != 0
    ours = [line for line in err.splitlines() if line.startswith("escape_mc")]
    assert ours == ["escape_mc: error: --sigma: needs a finite number, not 'nan'"], err
    # An output rank 0 cannot write: every process stops, none waits for the others.
    p = mpirun(2, *ARGS, f"--csv={tmp_path / 'missing' / 't.csv'}", f"--json={tmp_path / 's.json'}")
    out, err = p.communicate(timeout=120)
    assert p.returncode != 0
    assert len([line for line in err.splitlines() if line.startswith("escape_mc: error")]) == 1, err


BASINS_MPI = ROOT / "build" / "basins_mpi"


@pytest.mark.skipif(not BASINS_MPI.exists(), reason="no MPI build (build/basins_mpi)")
@pytest.mark.parametrize("n", [1, 2, 3])
def test_basins_over_any_process_count_are_the_serial_ones(tmp_path, n):
    import numpy as np

    args = ["--nx", "161", "--nv", "121", "--no-progress"]
    subprocess.run([str(ROOT / "build" / "basins"), *args, "--out-prefix", str(tmp_path / "s")], check=True,
                   stdout=subprocess.DEVNULL)
    env = dict(os.environ, OMP_NUM_THREADS="1", OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    p = subprocess.run([MPIRUN, "--oversubscribe", "-n", str(n), str(BASINS_MPI), *args, "--out-prefix",
                        str(tmp_path / "m")], env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                       timeout=300)
    assert p.returncode == 0, p.stderr
    np.testing.assert_array_equal(np.load(tmp_path / "m.npy"), np.load(tmp_path / "s.npy"))
    serial, mpi = (json.loads((tmp_path / f"{k}.json").read_text()) for k in ("s", "m"))
    assert mpi["fractions"] == serial["fractions"] and mpi["counts"] == serial["counts"]
    assert mpi["distributed"]["processes"] == n


RATE_MPI = ROOT / "build" / "escape_rate_mpi"
SPLITTING = ["--sigma", "0.0025", "--replicas", "50", "--kill", "5", "--seed", "5", "--no-progress"]
RATE_ARGS = [*SPLITTING, "--runs", "48"]
RATE_RESULTS = ("runs", "rate", "probability", "excursion_rate", "iterations", "trajectories", "steps")
needs_rate_mpi = pytest.mark.skipif(not RATE_MPI.exists(), reason="no MPI build (build/escape_rate_mpi)")


@pytest.fixture(scope="module")
def rate_serial(tmp_path_factory):
    d = tmp_path_factory.mktemp("rate")
    subprocess.run([str(ROOT / "build" / "escape_rate"), *RATE_ARGS, f"--json={d / 's.json'}"], check=True,
                   stdout=subprocess.DEVNULL)
    return json.loads((d / "s.json").read_text())


@needs_rate_mpi
@pytest.mark.parametrize("n", [1, 2, 3])
def test_splitting_over_any_process_count_is_the_serial_run(rate_serial, tmp_path, n):
    p = mpirun(n, *RATE_ARGS, f"--json={tmp_path / 's.json'}", "--checkpoint-every=0.05", command=RATE_MPI)
    out, err = p.communicate(timeout=300)
    assert p.returncode == 0, err
    got = json.loads((tmp_path / "s.json").read_text())
    for key in RATE_RESULTS:
        assert got[key] == rate_serial[key], key
    assert got["distributed"]["processes"] == n
    assert sum(got["distributed"]["work_items_per_process"]) == 48
    assert not (tmp_path / "s.json.checkpoint").exists()


@needs_rate_mpi
def test_splitting_stopped_with_two_and_resumed_with_three(tmp_path):
    args = [*SPLITTING, "--runs", "400"]
    ref = tmp_path / "ref"
    ref.mkdir()
    t0 = time.perf_counter()
    subprocess.run([str(ROOT / "build" / "escape_rate"), *args, f"--json={ref / 's.json'}"], check=True,
                   stdout=subprocess.DEVNULL)
    seconds = time.perf_counter() - t0
    p = mpirun(2, *args, f"--json={tmp_path / 's.json'}", "--checkpoint-every=0.1", command=RATE_MPI)
    mid_run(p, tmp_path / "s.json.checkpoint", lambda c: 0 < len(c["finished"]) < 400)
    p.send_signal(signal.SIGINT)
    p.communicate(timeout=120)
    checkpoint = tmp_path / "s.json.checkpoint"
    assert checkpoint.exists()
    assert json.loads((tmp_path / "s.json").read_text())["interrupted"] is True
    assert 0 < len(json.loads(checkpoint.read_text())["finished"]) < 400
    p = mpirun(3, *args, f"--json={tmp_path / 's.json'}", f"--resume={checkpoint}", command=RATE_MPI)
    out, err = p.communicate(timeout=600)
    assert p.returncode == 0, err
    got, want = (json.loads((d / "s.json").read_text()) for d in (tmp_path, ref))
    for key in RATE_RESULTS:
        assert got[key] == want[key], key


@needs_rate_mpi
def test_splitting_error_every_process_meets_is_one_line(tmp_path):
    # Too few periods for the direct run to leave A: every run on every process fails the same way.
    p = mpirun(3, *RATE_ARGS, "--max-periods", "3", f"--json={tmp_path / 's.json'}", command=RATE_MPI)
    out, err = p.communicate(timeout=120)
    assert p.returncode != 0
    ours = [line for line in err.splitlines() if line.startswith("escape_rate: error")]
    assert len(ours) == 1 and "left the start set A" in ours[0], err
    assert not (tmp_path / "s.json").exists()
