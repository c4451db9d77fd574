#!/usr/bin/env bash
# Set up (tools/setup.sh), then run the whole ctest suite. Non-zero exit on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
build_dir="${NAOKICK_BUILD_DIR:-build}"
ctest --test-dir "$build_dir" --output-on-failure -j2 "$@"
