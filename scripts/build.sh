#!/usr/bin/env bash
# Configures and builds herdsim into ./build (Release).
# Environment: HERDSIM_BUILD_DIR (default build), HERDSIM_WERROR=ON (warnings are errors),
#              HERDSIM_SANITIZE=ON (ASan+UBSan), HERDSIM_JOBS (default: all cores).
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${HERDSIM_BUILD_DIR:-build}
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE="${HERDSIM_BUILD_TYPE:-Release}" \
  -DCMAKE_COMPILE_WARNING_AS_ERROR="${HERDSIM_WERROR:-OFF}" \
  -DHERDSIM_SANITIZE="${HERDSIM_SANITIZE:-OFF}" >/dev/null
cmake --build "$dir" -j "${HERDSIM_JOBS:-$(nproc)}"
