"""escape_mc_mpi's and escape_rate_mpi's parallel efficiency here, each beside its serial command
in the same run, and the traffic per work item (a trial, a splitting run), for the argument on
paper about many nodes.

Every run has one OpenMP thread per process (the serial one too), so N processes use N cores;
the efficiency is T(serial) / (N T(N)). The results are checked identical to the serial run's.

    .venv/bin/python bench/mpi_scaling.py [--ranks 1 2] [--trials 64] [--periods 40000] [--sigma 0.0028]
                                          [--runs 96] [--splitting-sigma 0.002]
"""
from __future__ import annotations

import argparse
import json
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
# Per trial: one 8-byte fetch-and-add on rank 0 to claim it, its result (4 + 8 doubles, 96 bytes)
# gathered to rank 0 and broadcast back at the round's end (src/cli/distributed.hpp).
CLAIM_BYTES, RESULT_BYTES = 8, 96
# Per splitting run: the claim and one record of 16 doubles and a flag put into rank 0's ledger.
RUN_RECORD_BYTES = 136
RESULTS = ("runs", "rate", "probability", "excursion_rate", "iterations", "trajectories", "steps")


def rows(path):
    return [line for line in pathlib.Path(path).read_text().splitlines() if line and not line.startswith("#")]


def timed(args, env=None):
    t0 = time.perf_counter()
    subprocess.run(args, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env)
    return time.perf_counter() - t0


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--ranks", type=int, nargs="+", default=[1, 2])
    p.add_argument("--trials", type=int, default=64)
    p.add_argument("--periods", type=int, default=40000)
    p.add_argument("--sigma", type=float, default=0.0028)
    p.add_argument("--runs", type=int, default=96, help="splitting runs of escape_rate")
    p.add_argument("--splitting-sigma", type=float, default=0.002)
    p.add_argument("--json", help="write the table as JSON")
    a = p.parse_args()
    serial, mpi = ROOT / "build" / "escape_mc", ROOT / "build" / "escape_mc_mpi"
    mpirun = shutil.which("mpirun")
    if not (mpi.exists() and mpirun):
        print("no MPI build (build/escape_mc_mpi) or no mpirun: nothing to measure")
        return 1
    common = ["--sigma", str(a.sigma), "--trials", str(a.trials), "--periods", str(a.periods), "--seed", "5",
              "--no-progress", "--threads", "1"]
    env = dict(os.environ, OMP_NUM_THREADS="1", OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    out = []
    with tempfile.TemporaryDirectory() as d:
        base = timed([str(serial), *common, f"--csv={d}/s.csv", f"--json={d}/s.json"], env)
        summary = json.loads(pathlib.Path(f"{d}/s.json").read_text())
        work = summary["statistics"]["trials"]
        print(f"serial escape_mc, 1 thread: {base:.2f} s for {a.trials} trials x {a.periods} periods "
              f"(sigma {a.sigma:g}, {summary['settings']['scheme']})")
        for n in a.ranks:
            seconds = timed([mpirun, "--oversubscribe", "-n", str(n), str(mpi), *common, f"--csv={d}/m{n}.csv",
                             f"--json={d}/m{n}.json"], env)
            same = rows(f"{d}/m{n}.csv") == rows(f"{d}/s.csv")
            record = json.loads(pathlib.Path(f"{d}/m{n}.json").read_text())["distributed"]
            efficiency = base / (n * seconds)
            per_trial = seconds * n / work
            print(f"mpirun -n {n}: {seconds:.2f} s, efficiency {100 * efficiency:.0f}% against the serial run, "
                  f"trials per process {record['work_items_per_process']}, identical to serial: {same}")
            out.append(dict(ranks=n, seconds=seconds, serial_seconds=base, efficiency=efficiency, identical=same,
                            work_items_per_process=record["work_items_per_process"],
                            core_seconds_per_trial=per_trial))
    # Rank 0 answers one claim per trial: with a claim costing c seconds there (network atomics,
    # about 1e-6 s on InfiniBand, 1e-5 s over TCP) and each trial taking tau core-seconds, P cores
    # keep it busy a fraction P c / tau: the gathering is the bottleneck past P = tau / c.
    tau = out[0]["core_seconds_per_trial"] if out else base / work
    print(f"traffic per trial: {CLAIM_BYTES} B claim + {RESULT_BYTES} B result gathered + {RESULT_BYTES} B broadcast; "
          f"{tau * 1e3:.2f} core-ms per trial here, so rank 0 saturates at about {tau / 1e-6:.0f} cores with 1 us "
          f"claims or {tau / 1e-5:.0f} with 10 us")
    # The splitting: runs of escape_rate, each finished one put into rank 0's ledger at once.
    rate, rate_mpi = ROOT / "build" / "escape_rate", ROOT / "build" / "escape_rate_mpi"
    splitting = []
    if rate_mpi.exists():
        args = ["--sigma", str(a.splitting_sigma), "--runs", str(a.runs), "--seed", "5", "--no-progress", "--threads", "1"]
        with tempfile.TemporaryDirectory() as d:
            base = timed([str(rate), *args, f"--json={d}/s.json"], env)
            want = json.loads(pathlib.Path(f"{d}/s.json").read_text())
            print(f"serial escape_rate, 1 thread: {base:.2f} s for {a.runs} runs of {want['settings']['replicas']} "
                  f"replicas (sigma {a.splitting_sigma:g}, rate {want['rate']['value']:.3g} per period)")
            for n in a.ranks:
                seconds = timed([mpirun, "--oversubscribe", "-n", str(n), str(rate_mpi), *args, f"--json={d}/m{n}.json"], env)
                got = json.loads(pathlib.Path(f"{d}/m{n}.json").read_text())
                same = all(got[k] == want[k] for k in RESULTS)
                efficiency = base / (n * seconds)
                print(f"escape_rate_mpi -n {n}: {seconds:.2f} s, efficiency {100 * efficiency:.0f}% against the serial "
                      f"run, runs per process {got['distributed']['work_items_per_process']}, identical to serial: {same}")
                splitting.append(dict(ranks=n, seconds=seconds, serial_seconds=base, efficiency=efficiency, identical=same,
                                      work_items_per_process=got["distributed"]["work_items_per_process"],
                                      core_seconds_per_run=seconds * n / a.runs))
        per_run = splitting[0]["core_seconds_per_run"] if splitting else base / a.runs
        print(f"traffic per splitting run: {CLAIM_BYTES} B claim + {RUN_RECORD_BYTES} B record put to rank 0; "
              f"{per_run:.3f} core-s per run here, so rank 0 saturates at about {per_run / 1e-5:.0f} cores with 10 us "
              f"per item")
    else:
        print("no build/escape_rate_mpi: the splitting is not measured")
    if a.json:
        pathlib.Path(a.json).write_text(json.dumps(dict(runs=out, core_seconds_per_trial=tau, splitting=splitting),
                                                   indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
