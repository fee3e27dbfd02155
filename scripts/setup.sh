#!/usr/bin/env bash
# Installs what escapade needs on a Debian machine, then the Python environment in .venv.
# Safe to run twice: each step checks first and does nothing when its work is already done.
set -euo pipefail
cd "$(dirname "$0")/.."

debian_packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libsundials-dev libnlopt-cxx-dev librandom123-dev libboost-math-dev
  catch2 libcli11-dev nlohmann-json3-dev
  python3-dev python3-venv
)
# --mpi (or ESCAPADE_MPI=ON): OpenMPI too, for escape_mc_mpi, basins_mpi and escape_rate_mpi (built whenever MPI is found).
# --system: the Debian packages alone (the commands need no Python; the main job stops there).
mpi="${ESCAPADE_MPI:-}" system_only=""
for arg in "$@"; do
  case "$arg" in
    --mpi) mpi=ON ;;
    --system) system_only=1 ;;
    *) echo "setup: unknown option '$arg' (--mpi, --system)" >&2; exit 2 ;;
  esac
done
if [[ "$mpi" == "ON" ]]; then
  debian_packages+=(libopenmpi-dev openmpi-bin)
fi
missing=()
for p in "${debian_packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing Debian packages: ${missing[*]}" >&2
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
[ -n "$system_only" ] && exit 0

# mypy (stubtest) and pybind11-stubgen check python/escapade/_core.pyi against the module; the
# stub is pybind11-stubgen's output, so its version is pinned (scripts/stubs.sh regenerates it).
# jsonschema, sphinx, furo, myst-nb and ipykernel: the output schemas' and the site's tests; numba
# compiles the Python models' functions (escapade.python_model).
python_packages=(numpy scipy pytest pybind11 scikit-build-core matplotlib tqdm pandas xarray mypy pybind11-stubgen==3.0.0
                 jsonschema sphinx furo myst-nb ipykernel numba)
if [ ! -x .venv/bin/python ]; then
  echo "setup: creating the virtual environment .venv" >&2
  python3 -m venv .venv
fi
if ! .venv/bin/python -c "import numpy, scipy, pytest, pybind11, scikit_build_core, matplotlib, tqdm, pandas, xarray, mypy, pybind11_stubgen, jsonschema, sphinx, furo, myst_nb, ipykernel, numba" 2>/dev/null; then
  echo "setup: installing Python packages: ${python_packages[*]}" >&2
  .venv/bin/python -m pip install -q --upgrade pip
  .venv/bin/python -m pip install -q "${python_packages[@]}"
fi

# escapade itself, editable: `import escapade` in .venv reads python/escapade, where CMake builds
# the module. pip's build (scikit-build-core) runs in build/ with the tests and benchmarks on,
# the same tree as `cmake --preset default`, so the C++ is compiled once for both.
if ! .venv/bin/python -m pip show -q escapade >/dev/null 2>&1; then
  echo "setup: installing escapade into .venv (editable; builds the C++ in build/)" >&2
  CMAKE_GENERATOR=Ninja .venv/bin/python -m pip install -q --no-build-isolation --no-deps -e . \
    -Cbuild-dir=build -Ccmake.define.ESCAPADE_BUILD_TESTS=ON -Ccmake.define.ESCAPADE_BUILD_BENCH=ON \
    -Ccmake.define.ESCAPADE_BUILD_PYTHON=ON -Ccmake.define.ESCAPADE_MPI=AUTO \
    -Ccmake.define.ESCAPADE_NATIVE=ON
fi
