#!/usr/bin/env bash
# The main job on the paper's defaults: set up, build, run escape_mc (Omega = 0.9, sigma = 0.0045,
# 200 trials x 5000 periods, ou-strang at 128 steps a period, from the high attractor); outputs go
# to out/.
# Extra arguments go to escape_mc (try --help).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh
mkdir -p out
exec ./build/escape_mc --csv out/escape_mc_trials.csv --json out/escape_mc_summary.json "$@"
