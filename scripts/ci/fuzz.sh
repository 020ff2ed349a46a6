#!/usr/bin/env bash
# CI: builds the four libFuzzer targets of fuzz/ (clang, AddressSanitizer and
# UndefinedBehaviorSanitizer) in build-fuzz and runs each from its committed
# corpus (fuzz/corpus/<target>, copied: new inputs do not go into the tree)
# with the fixed seed SMVG_FUZZ_SEED (default 1) for a fixed number of inputs
# (about a minute each, in two queues on 2 cores; SMVG_FUZZ_SECONDS, default
# 120, caps the time), so that CI explores the same inputs on every run: the
# long sessions of fuzz/README.md are where new inputs are explored.  libFuzzer
# feeds the operands of traced comparisons, heap pointers among them, back
# into its mutations, so the targets run with address-space randomisation off
# (setarch -R) and without rereading the corpus every second (-reload=0, whose
# allocations depend on the time): with either left on, the same seed explored
# different inputs from run to run.  Fails on any crash, sanitizer
# report, leak, timeout (10 s per input) or out-of-memory (2 GB); the input
# is kept in build-fuzz/artifacts/<target>/.
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds="${SMVG_FUZZ_SECONDS:-120}"
seed="${SMVG_FUZZ_SEED:-1}"
cxx="${SMVG_FUZZ_CXX:-clang++-14}"
if ! command -v "$cxx" >/dev/null; then
  echo "fuzz.sh: $cxx not found (Debian: apt-get install clang-14 libclang-rt-14-dev)" >&2
  exit 1
fi
cmake -S fuzz -B build-fuzz -DCMAKE_CXX_COMPILER="$cxx" >/dev/null
cmake --build build-fuzz -j2
# One target from its corpus; its log is printed when it fails.
run_target() {
  local target="$1" runs="$2" corpus log
  corpus="$(mktemp -d)"
  cp -r "fuzz/corpus/$target/." "$corpus/"
  mkdir -p "build-fuzz/artifacts/$target"
  log="build-fuzz/$target.log"
  if ! setarch "$(uname -m)" -R "build-fuzz/$target" "$corpus" -seed="$seed" -runs="$runs" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -reload=0 \
       -artifact_prefix="build-fuzz/artifacts/$target/" -print_final_stats=1 >"$log" 2>&1; then
    rm -rf "$corpus"
    cat "$log"
    echo "fuzz.sh: $target failed; the input is in build-fuzz/artifacts/$target/" >&2
    return 1
  fi
  rm -rf "$corpus"
  echo "fuzz.sh: $target, $runs inputs from seed $seed and $(ls "fuzz/corpus/$target" | wc -l) in the corpus:" \
       "$(grep -E "^(#[0-9]+ *DONE|stat::number_of_executed_units|stat::peak_rss_mb)" "$log" | tr '\n' ' ')"
}
# From the committed corpora, these first inputs of seed 1 are green.  Each
# target runs on one core: two queues, one per core, balanced on measured
# times (2 cores, 2026-12-25: fuzz_read_mesh 67 s and fuzz_cone_slivers 53 s;
# fuzz_flat_slivers 78 s and fuzz_random_mesh 13 s for 2,000 inputs, so
# 4,000 here): 2 minutes, where the same runs in two pairs took 2.4.
queue() {
  local status=0
  while [ $# -gt 0 ]; do run_target "$1" "$2" || status=1; shift 2; done
  return $status
}
status=0
queue fuzz_read_mesh 80000 fuzz_cone_slivers 4000 & a=$!
queue fuzz_flat_slivers 4000 fuzz_random_mesh 4000 & b=$!   # up to 40 propagations each; SMSP runs on each random mesh
wait $a || status=1
wait $b || status=1
[ "$status" = 0 ] || exit 1
echo "fuzz.sh: no crash"
