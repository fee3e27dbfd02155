#!/usr/bin/env bash
# Every test: set up, build, then the C++ tests through CTest and the Python tests through pytest.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh
ctest --preset default -j "$(nproc)"
.venv/bin/python -m pytest tests/python -q
