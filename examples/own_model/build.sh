#!/usr/bin/env bash
# escapade's commands built for one model of your own (here QuinticBeam, quintic_beam.hpp) and the
# paper's Duffing only: a few minutes, against half an hour for every shipped model. Then one
# frequency response and one Monte Carlo run of it. Usage: examples/own_model/build.sh [BUILD_DIR]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="${1:-$root/build-own-model}"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DESCAPADE_NATIVE=ON -DESCAPADE_MPI=OFF \
  -DESCAPADE_USER_MODEL=QuinticBeam -DESCAPADE_USER_MODEL_HEADER="$here/quintic_beam.hpp"
cmake --build "$build" --target escape_mc frequency_response
"$build/frequency_response" --system quintic-beam --json "$build/quintic_response.json" --csv "$build/quintic_response.csv"
"$build/escape_mc" --system quintic-beam --sigma 0.005 --trials 200 --json "$build/quintic_escape.json" --csv "$build/quintic_trials.csv"
