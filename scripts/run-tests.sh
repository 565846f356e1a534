#!/usr/bin/env bash
# The test command of README.md (and of .ci/run): configure Release into build/, build, run ctest
# (two tests at a time: 2 cores).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2
ctest --test-dir build --output-on-failure -j2
