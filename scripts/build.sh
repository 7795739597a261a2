#!/usr/bin/env bash
# Configures and builds xefg (Release by default) into BUILD_DIR (default: build).
# Extra arguments go to CMake's configure step, e.g. -DXEFG_SANITIZE=ON.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir="${BUILD_DIR:-build}"
jobs="${JOBS:-2}"
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}" "$@"
cmake --build "$build_dir" -j "$jobs" ${TARGETS:+--target $TARGETS}
