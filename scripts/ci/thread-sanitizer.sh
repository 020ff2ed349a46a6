#!/usr/bin/env bash
# CI: the batch tests under ThreadSanitizer, in a build of their own
# (build-tsan): Debug at -O1, CGAL's assertions off as in sanitizers.sh.
# Debian's TBB is not instrumented: TSan cannot see the synchronisation of its
# scheduler and reports its task hand-offs as races (tbb::detail::d1::start_for
# read by a worker after the main thread wrote it).  So this build leaves TBB
# out (SMVG_WITH_TBB=OFF) and the concurrency it checks is that of
# Batch_options.concurrent_calls_and_queries_on_one_object: distance_matrix()
# called from two std::threads on one object while a third queries it, sharing
# the internal mesh, the traits and the filtered traits' atomic counter, which
# is what the TBB workers share.
set -euo pipefail
cd "$(dirname "$0")/../.."
cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=Debug -DCGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE=TRUE \
  -DSMVG_BUILD_PYTHON=OFF -DSMVG_WITH_TBB=OFF \
  -DCMAKE_CXX_FLAGS="-fsanitize=thread -fno-omit-frame-pointer -DCGAL_NDEBUG -O1" \
  >/dev/null
cmake --build build-tsan -j2 --target test_batch
TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1" build-tsan/bin/test_batch
