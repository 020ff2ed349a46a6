#!/usr/bin/env bash
# CI: the batch tests (distance_matrix() on several threads, the filtered
# traits' shared counter) under ThreadSanitizer, in a build of their own
# (build-tsan): Debug at -O1, CGAL's assertions off as in sanitizers.sh.
# TBB itself is not instrumented; its synchronisation is seen through the
# pthread and atomic interceptors.
set -euo pipefail
cd "$(dirname "$0")/../.."
cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=Debug -DCGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE=TRUE \
  -DSMVG_BUILD_PYTHON=OFF \
  -DCMAKE_CXX_FLAGS="-fsanitize=thread -fno-omit-frame-pointer -DCGAL_NDEBUG -O1" \
  >/dev/null
cmake --build build-tsan -j2 --target test_batch
TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1" build-tsan/bin/test_batch
