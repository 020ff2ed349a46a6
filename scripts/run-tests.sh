#!/usr/bin/env bash
# Builds everything in Release and runs all tests (labels unit and extended).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2
cd build
ctest -L unit --output-on-failure -j2
ctest -L extended --output-on-failure -j2
