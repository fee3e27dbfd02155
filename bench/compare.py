"""escapade's Euler-Maruyama throughput beside numpy and numba on the same work, in one run.

The paper's problem (Omega = 0.9, sigma = 0.0045, dt = 1e-4, from the high attractor). Prints
nanoseconds per step per trajectory and per normal draw, and each baseline's ratio to escapade at
the same thread count (the machine is shared and noisy: the ratios are the figures to read).

    ./scripts/build.sh && .venv/bin/python bench/compare.py [--json out/bench.json]
"""
import argparse
import json
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[1]


def escapade_figures():
    out = subprocess.run([str(ROOT / "build" / "bench" / "bench_euler_maruyama")], capture_output=True, text=True,
                         check=True).stdout
    rows = [json.loads(line) for line in out.splitlines() if line.startswith("{")]
    figures = {(r["what"], r["threads"]): r["ns"] for r in rows if r["what"] != "scheme_step"}
    schemes = {(r["scheme"], r["threads"]): r["ns"] for r in rows if r["what"] == "scheme_step"}
    return figures, schemes


def baseline_figures():
    try:
        import numba  # noqa: F401
    except ImportError:
        subprocess.run([sys.executable, "-m", "pip", "install", "-q", "numba"], check=True)
    with tempfile.TemporaryDirectory() as tmp:
        path = pathlib.Path(tmp) / "baselines.json"
        subprocess.run([sys.executable, str(ROOT / "bench" / "python_baselines.py"), "--json", str(path)], check=True,
                       stdout=subprocess.DEVNULL)
        return json.loads(path.read_text())


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--json", help="also write the table as JSON")
    args = p.parse_args()
    ours, schemes = escapade_figures()
    baselines = baseline_figures()
    rows = [("escapade", t, ours[("em_step", t)], ours[("normal", t)]) for t in (1, 2)]
    rows += [(r["method"], r["threads"], r["step"]["median_ns"], r["normal"]["median_ns"]) for r in baselines["results"]]
    print(f"{'method':<14} {'threads':>7} {'ns/step/traj':>13} {'x escapade':>11} {'ns/normal':>10} {'x escapade':>11}")
    for method, threads, step, normal in rows:
        print(f"{method:<14} {threads:>7d} {step:>13.2f} {step / ours[('em_step', threads)]:>11.1f} "
              f"{normal:>10.2f} {normal / ours[('normal', threads)]:>11.1f}")
    print("targets on this machine: escapade <= 2.5 ns/step/traj on 1 core, <= 1.5 on 2; "
          "the paper's simulations took about 8600 ns")
    print()
    print(f"{'scheme':<30} {'threads':>7} {'ns/step/traj':>13} {'x explicit':>11}   (same run, dt = 1e-4)")
    for (scheme, threads), ns in sorted(schemes.items(), key=lambda kv: (kv[0][1], kv[0][0])):
        print(f"{scheme:<30} {threads:>7d} {ns:>13.2f} {ns / schemes[('euler-maruyama', threads)]:>11.2f}")
    if args.json:
        pathlib.Path(args.json).write_text(json.dumps({"rows": rows, "baselines": baselines,
                                                       "schemes": [dict(scheme=k[0], threads=k[1], ns=v)
                                                                   for k, v in schemes.items()]}, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
