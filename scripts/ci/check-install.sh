#!/usr/bin/env bash
# Checks that other CMake projects can use the package, on a fresh machine
# with scripts/install-dependencies.sh run:
#  1. `cmake --install` to a temporary prefix installs the headers and a
#     package configuration (configured with tests, examples, benchmark and
#     Python off: a header-only install compiles nothing and needs neither
#     Eigen nor GoogleTest);
#  2. the consumer project test/Surface_mesh_vtp_geodesic/consumer finds it
#     with find_package() through CMAKE_PREFIX_PATH, builds against the
#     installed headers (not the source tree) and runs: exact distances on a
#     cube against the unfolding; a version newer than the package's is refused;
#  3. a parent project add_subdirectory()s the repository, which must then
#     build no test, example or benchmark, keep the parent's build type and
#     output directory, and builds and runs the same consumer;
#  4. the examples, copied alone with their headers (no data/), build against
#     the installed package and run on their embedded fallback mesh.
# Everything happens in a temporary directory, removed at the end.
#   scripts/ci/check-install.sh            (about 3 minutes on 2 cores)
set -euo pipefail
SRC="$(cd "$(dirname "$0")/../.." && pwd)"
WORK="$(mktemp -d "${TMPDIR:-/tmp}/smvg-check-install.XXXXXX")"
trap 'rm -rf "$WORK"' EXIT
JOBS="${JOBS:-2}"
LAUNCHER=()
if command -v ccache >/dev/null; then LAUNCHER=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
unset CGAL_DATA_DIR
step() { echo "== check-install: $*"; }
fail() { echo "check-install: FAILED: $*" >&2; exit 1; }

step "1. install to $WORK/prefix"
cmake -S "$SRC" -B "$WORK/package" -DSMVG_BUILD_TESTS=OFF -DSMVG_BUILD_EXAMPLES=OFF \
  -DSMVG_BUILD_BENCHMARK=OFF -DSMVG_BUILD_PYTHON=OFF >"$WORK/package.log" || { cat "$WORK/package.log"; fail "configure"; }
cmake --install "$WORK/package" --prefix "$WORK/prefix" >/dev/null
for f in include/CGAL/Surface_mesh_vtp_geodesic.h \
         include/CGAL/Surface_mesh_vtp_geodesic/Surface_mesh_vtp_geodesic.h \
         share/cmake/Surface_mesh_vtp_geodesic/Surface_mesh_vtp_geodesicConfig.cmake \
         share/cmake/Surface_mesh_vtp_geodesic/Surface_mesh_vtp_geodesicConfigVersion.cmake \
         share/cmake/Surface_mesh_vtp_geodesic/Surface_mesh_vtp_geodesicTargets.cmake \
         share/doc/Surface_mesh_vtp_geodesic/LICENSE; do
  [ -f "$WORK/prefix/$f" ] || fail "$f is not installed"
done
if grep -rqiE 'eigen|gtest' "$WORK/prefix/share/cmake"; then fail "the package configuration mentions Eigen or GoogleTest"; fi

step "2. consumer with find_package(Surface_mesh_vtp_geodesic) from the prefix"
# Makefiles, whatever CMAKE_GENERATOR says: flags.make shows the include path.
cmake -G "Unix Makefiles" -S "$SRC/test/Surface_mesh_vtp_geodesic/consumer" -B "$WORK/consumer" \
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$WORK/prefix" "${LAUNCHER[@]}" >/dev/null
flags="$WORK/consumer/CMakeFiles/smvg_consumer.dir/flags.make"
grep -q -- "$WORK/prefix/include" "$flags" || fail "the consumer does not use the installed headers"
if grep -q -- "$SRC/include" "$flags"; then fail "the consumer uses the source tree's headers"; fi
cmake --build "$WORK/consumer" -j"$JOBS" >/dev/null
"$WORK/consumer/smvg_consumer"
mkdir -p "$WORK/too-new"
cat >"$WORK/too-new/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.14)
project(Smvg_too_new LANGUAGES CXX)
find_package(Surface_mesh_vtp_geodesic 99 REQUIRED)
CMAKE
if cmake -S "$WORK/too-new" -B "$WORK/too-new/build" -DCMAKE_PREFIX_PATH="$WORK/prefix" >"$WORK/too-new.log" 2>&1; then
  fail "find_package(Surface_mesh_vtp_geodesic 99) accepted version $(grep -o 'PACKAGE_VERSION "[^"]*"' \
    "$WORK/prefix/share/cmake/Surface_mesh_vtp_geodesic/Surface_mesh_vtp_geodesicConfigVersion.cmake")"
fi
grep -q "version" "$WORK/too-new.log" || { cat "$WORK/too-new.log"; fail "the version was not what refused 99"; }

step "3. parent project with add_subdirectory(<repository>)"
mkdir -p "$WORK/parent"
cat >"$WORK/parent/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.14)
project(Smvg_parent LANGUAGES CXX)
add_subdirectory("${SMVG_SOURCE_DIR}" smvg)
foreach(target vtp_geodesic_distances vtp_single_source vtp_surface_queries vtp_kernel_comparison vtp_migrating_from_smsp
               vtp_benchmark smvg_test_oracle test_against_smsp)
  if(TARGET ${target})
    message(FATAL_ERROR "add_subdirectory built ${target}: tests, examples and benchmark must be off")
  endif()
endforeach()
if(DEFINED CMAKE_RUNTIME_OUTPUT_DIRECTORY)
  message(FATAL_ERROR "add_subdirectory set CMAKE_RUNTIME_OUTPUT_DIRECTORY for the parent")
endif()
if(NOT "${CMAKE_BUILD_TYPE}" STREQUAL "${PARENT_BUILD_TYPE}")
  message(FATAL_ERROR "add_subdirectory changed the parent's build type to '${CMAKE_BUILD_TYPE}'")
endif()
add_subdirectory("${SMVG_SOURCE_DIR}/test/Surface_mesh_vtp_geodesic/consumer" consumer)
CMAKE
# No build type given: the subproject must not choose one (CGAL's notice
# about the empty build type is expected, and silenced).
cmake -S "$WORK/parent" -B "$WORK/parent/build" -DSMVG_SOURCE_DIR="$SRC" -DPARENT_BUILD_TYPE= \
  -DCGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE=TRUE "${LAUNCHER[@]}" >/dev/null
cmake --build "$WORK/parent/build" -j"$JOBS" >/dev/null
"$WORK/parent/build/consumer/smvg_consumer"

step "4. the examples alone, against the installed package"
mkdir -p "$WORK/examples/run"
EXAMPLES="vtp_single_source vtp_surface_queries vtp_kernel_comparison vtp_migrating_from_smsp"
for f in $EXAMPLES; do cp "$SRC/examples/Surface_mesh_vtp_geodesic/$f.cpp" "$WORK/examples/"; done
cp "$SRC"/examples/Surface_mesh_vtp_geodesic/*.h "$WORK/examples/"
cat >"$WORK/examples/CMakeLists.txt" <<CMAKE
cmake_minimum_required(VERSION 3.14)
project(Smvg_examples LANGUAGES CXX)
find_package(Surface_mesh_vtp_geodesic REQUIRED)
foreach(example $EXAMPLES)
  add_executable(\${example} \${example}.cpp)
  target_link_libraries(\${example} PRIVATE CGAL::Surface_mesh_vtp_geodesic)
endforeach()
CMAKE
cmake -S "$WORK/examples" -B "$WORK/examples/build" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$WORK/prefix" "${LAUNCHER[@]}" >/dev/null
cmake --build "$WORK/examples/build" -j"$JOBS" >/dev/null
for e in $EXAMPLES; do
  (cd "$WORK/examples/run" && "$WORK/examples/build/$e") >"$WORK/examples/$e.out" 2>&1 \
    || { cat "$WORK/examples/$e.out"; fail "$e exited with an error"; }
  grep -q "embedded unit cube" "$WORK/examples/$e.out" || { cat "$WORK/examples/$e.out"; fail "$e did not use its embedded mesh"; }
  echo "$e: ran on the embedded cube"
done

echo "check-install: all passed"
