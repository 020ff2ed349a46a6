#!/usr/bin/env bash
# CI: the unit tests under AddressSanitizer and UndefinedBehaviorSanitizer, in
# a build of their own (build-asan): Debug at -O1, every sanitizer report
# fatal, CGAL's own assertions off (CGAL_NDEBUG: CGAL 5.5's
# Surface_mesh_shortest_path, the tests' oracle, asserts on inputs it answers).
#
# The slowest SMSP comparisons (refined_elephant.off, the Smsp_defects cases,
# the Gmpfr runs of test_high_precision, not even built: 55 % of the test
# time under the sanitizers, and numerics the Release job checks already)
# are left out unless SMVG_SANITIZE_ALL=1.
# The tool is built without the paper's variants (SMVG_TOOL_VARIANTS=OFF: the
# rule sets vtp and approximation with the default merger and wavefront, 6
# instantiations instead of 36; its unit compiles in 103 s instead of 384 s);
# test_rule_sets runs every variant under the sanitizers.
# Built with clang (SMVG_SANITIZE_CXX, default clang++-14, the fuzz targets'
# compiler): it compiles these units about 35 % faster than g++ at -O1.
# Measured on 2 cores, idle: cold build 6.8 min (8.3 with the variants), tests 3.3 min.
set -euo pipefail
cd "$(dirname "$0")/../.."
cxx="${SMVG_SANITIZE_CXX:-clang++-14}"
if ! command -v "$cxx" >/dev/null; then
  echo "sanitizers.sh: $cxx not found (Debian: apt-get install clang-14 libclang-rt-14-dev)" >&2
  exit 1
fi
# Line tables only (-g1): enough for the reports' stack traces, and much
# quicker to compile than full debug information.
cmake -S . -B build-asan -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=Debug -DCGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE=TRUE \
  -DCMAKE_CXX_FLAGS_DEBUG="-g1" -DSMVG_BUILD_PYTHON=OFF -DSMVG_BUILD_BENCHMARK=OFF -DSMVG_TOOL_VARIANTS=OFF \
  -DCMAKE_CXX_FLAGS="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all -DCGAL_NDEBUG -O1" \
  >/dev/null
# The programs and tests of the unit label only (not the extended sweep, the benchmark or the examples).
cmake --build build-asan -j2 --target smvg_sanitized_programs
if [ "${SMVG_SANITIZE_ALL:-0}" = 1 ]; then cmake --build build-asan -j2 --target test_high_precision; fi
cd build-asan
# Also left out: the examples (not built here) and the compile-failure checks (no code runs).
exclude=(-E "refined_elephant|Smsp_defects|High_precision|Approximation.*(bunny00|blade)|^example_|_is_refused$")
if [ "${SMVG_SANITIZE_ALL:-0}" = 1 ]; then exclude=(-E "^example_|_is_refused$"); fi
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest -L unit "${exclude[@]}" --output-on-failure -j2
