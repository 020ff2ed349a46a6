#!/usr/bin/env bash
# Builds the user manual and the reference with Doxygen into build/doc/html/
# (or into $1/html), from doc/Surface_mesh_vtp_geodesic/Doxyfile, and fails
# on any Doxygen warning.  Installs nothing: scripts/install-dependencies.sh
# brings doxygen, graphviz and bibtex (texlive-binaries) from Debian.  CI runs
# it as is; it takes a few seconds.
#   scripts/build-docs.sh [OUTPUT_DIR]        then open build/doc/html/index.html
set -euo pipefail
SRC="$(cd "$(dirname "$0")/.." && pwd)"
OUT="${1:-$SRC/build/doc}"
for tool in doxygen dot bibtex perl; do
  command -v "$tool" >/dev/null || { echo "build-docs: $tool not found (run scripts/install-dependencies.sh)" >&2; exit 1; }
done
mkdir -p "$OUT"
OUT="$(cd "$OUT" && pwd)"
rm -rf "$OUT/html"
export SMVG_SOURCE_DIR="$SRC" SMVG_DOC_OUTPUT="$OUT"
# Debian's bibtex without texlive-base has no texmf.cnf: tell it to look for
# doxygen's style file and the bibliography where doxygen runs it.
export BSTINPUTS=. BIBINPUTS=.
log="$OUT/doxygen-warnings.log"
status=0
(cd "$OUT" && doxygen "$SRC/doc/Surface_mesh_vtp_geodesic/Doxyfile") 2>"$log" || status=$?
if [ "$status" -ne 0 ] || [ -s "$log" ]; then
  cat "$log" >&2
  echo "build-docs: FAILED (doxygen exit status $status, $(wc -l <"$log") line(s) of warnings above)" >&2
  exit 1
fi
[ -f "$OUT/html/index.html" ] || { echo "build-docs: no index.html written" >&2; exit 1; }
echo "build-docs: $OUT/html/index.html"
