#!/usr/bin/env bash
# Runs the tests of the Python module vtp_geodesic (python/tests, pytest) on a
# configured and built tree, with the interpreter the module was built for
# (Python3_EXECUTABLE in the cache: Debian's /usr/bin/python3 by default), then
# checks that `cmake --install` puts an importable module under a prefix, in
# SMVG_PYTHON_INSTALL_DIR (lib/python3.X/site-packages).
#   scripts/ci/python-tests.sh [BUILD_DIR]        (default build/; a few seconds)
set -euo pipefail
SRC="$(cd "$(dirname "$0")/../.." && pwd)"
BUILD="$(cd "${1:-$SRC/build}" && pwd)"
fail() { echo "python-tests: FAILED: $*" >&2; exit 1; }
cache_value() { sed -n "s/^$1:[A-Z]*=//p" "$BUILD/CMakeCache.txt"; }

[ -f "$BUILD/CMakeCache.txt" ] || fail "$BUILD is not a configured build tree"
PYTHON="$(cache_value Python3_EXECUTABLE)"
[ -n "$PYTHON" ] || fail "the build has no Python3_EXECUTABLE: was it configured with SMVG_BUILD_PYTHON=ON and pybind11?"
ls "$BUILD"/python/vtp_geodesic*.so >/dev/null 2>&1 || fail "no module in $BUILD/python: build the target vtp_geodesic_python"

export PYTHONDONTWRITEBYTECODE=1
PYTHONPATH="$BUILD/python" SMVG_CLI_TOOL="$BUILD/bin/vtp_geodesic_distances" \
SMVG_CGAL_MESHES_DIR="$BUILD/cgal-data/data/meshes" SMVG_README="$SRC/README.md" \
  "$PYTHON" -m pytest -q -rs -p no:cacheprovider "$SRC/python/tests"

WORK="$(mktemp -d "${TMPDIR:-/tmp}/smvg-python-install.XXXXXX")"
trap 'rm -rf "$WORK"' EXIT
cmake --install "$BUILD" --prefix "$WORK/prefix" >/dev/null
SITE="$WORK/prefix/$(cache_value SMVG_PYTHON_INSTALL_DIR)"
ls "$SITE"/vtp_geodesic*.so >/dev/null 2>&1 || fail "cmake --install put no module in $SITE"
(cd "$WORK" && PYTHONPATH="$SITE" "$PYTHON" - "$SITE" <<'PY') || fail "the installed module does not run"
import sys, numpy as np, vtp_geodesic
assert vtp_geodesic.__file__.startswith(sys.argv[1]), vtp_geodesic.__file__
V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=float)
F = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
assert list(vtp_geodesic.distances(V, F, 0)) == [0, 1, 1, 1]
PY
echo "python-tests: all passed (installed module: $SITE)"
