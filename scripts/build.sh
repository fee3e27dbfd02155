#!/usr/bin/env bash
# Installs what is missing, then configures and builds everything (CMake preset "default").
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
cmake --preset default >/dev/null
cmake --build --preset default -j "$(nproc)"
