#!/usr/bin/env bash
# packaging/fuzz.sh SECONDS [TARGET...]: builds the libFuzzer targets (preset "fuzz":
# clang, ASan + UBSan, no GUI) and runs each for SECONDS with its seed corpus
# (inputs of our tests and the shipped examples), its dictionary, a memory limit and
# a per-input time limit. Exits 1 if any target finds a crash, a hang, a memory
# runaway or an escaped exception; the inputs are in build-fuzz/findings/<target>/.
# Keep each finding as tests/fuzz/regressions/<target>/<name> (see the README there).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [ $# -lt 1 ] || ! [[ "$1" =~ ^[0-9]+$ ]] || [ "$1" -lt 1 ]; then
  echo "usage: packaging/fuzz.sh SECONDS [gcode|scenario|dxf|csv|study|capture ...]" >&2
  exit 2
fi
SECONDS_PER_TARGET="$1"
shift
TARGETS=("$@")
[ ${#TARGETS[@]} -gt 0 ] || TARGETS=(gcode scenario dxf csv study capture)

source "$ROOT/packaging/setup.sh"
contourlab_install_fuzz_packages

BUILD="${FUZZ_BUILD_DIR:-$ROOT/build-fuzz}"
RSS_MB="${FUZZ_RSS_LIMIT_MB:-2048}"   # a single input may not need more than this
TIMEOUT_S="${FUZZ_TIMEOUT_S:-10}"     # nor run longer than this
MAX_LEN="${FUZZ_MAX_LEN:-65536}"      # bytes; long enough for deep nesting
cd "$ROOT"
if [ ! -f "$BUILD/CMakeCache.txt" ]; then
  cmake --preset fuzz -B "$BUILD"
fi
exe=()
for t in "${TARGETS[@]}"; do exe+=("fuzz_$t"); done
cmake --build "$BUILD" -j "$(nproc 2>/dev/null || echo 2)" --target "${exe[@]}"

dict_of() {
  case "$1" in
    gcode) echo gcode.dict ;; dxf) echo dxf.dict ;; csv) echo csv.dict ;; capture) echo capture.dict ;; *) echo json.dict ;;
  esac
}

failed=()
summary=()
for t in "${TARGETS[@]}"; do
  corpus="$BUILD/corpus/$t"
  findings="$BUILD/findings/$t"
  mkdir -p "$corpus" "$findings"
  # The seeds, listed by CMake (tests/fuzz/CMakeLists.txt); the corpus grows across runs.
  while IFS= read -r f; do
    [ -n "$f" ] && [ -f "$f" ] && [ "$(stat -c %s "$f")" -le "$MAX_LEN" ] && cp -n "$f" "$corpus/" 2>/dev/null || true
  done < "$BUILD/tests/fuzz/seeds_$t.txt"
  # Earlier findings too: libFuzzer runs its corpus first, so each one is replayed
  # under clang's full -fsanitize=undefined (float-cast-overflow included, which the
  # GCC asan stage's replay does not check).
  for f in "$ROOT/tests/fuzz/regressions/$t"/*; do
    case "$f" in */README*) continue ;; esac
    [ -f "$f" ] && cp -n "$f" "$corpus/" 2>/dev/null || true
  done
  log="$BUILD/fuzz_$t.log"
  echo "fuzz: $t for ${SECONDS_PER_TARGET} s ($(ls "$corpus" | wc -l) corpus inputs)"
  rc=0
  ( cd "$BUILD" && ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=0}" \
    UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}" \
    "$BUILD/tests/fuzz/fuzz_$t" -max_total_time="$SECONDS_PER_TARGET" -rss_limit_mb="$RSS_MB" \
      -malloc_limit_mb="$RSS_MB" -timeout="$TIMEOUT_S" -max_len="$MAX_LEN" \
      -dict="$ROOT/tests/fuzz/dict/$(dict_of "$t")" -artifact_prefix="$findings/" \
      -print_final_stats=1 -close_fd_mask=1 "$corpus" ) > "$log" 2>&1 || rc=$?
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  if [ "$rc" -ne 0 ]; then
    failed+=("$t")
    summary+=("$t: FINDING (exit $rc) after $execs runs; see $log and $findings/")
    grep -E "^(==[0-9]+==ERROR|SUMMARY|fuzz |artifact_prefix|Test unit written)" "$log" | head -20 >&2 || true
  else
    summary+=("$t: $execs runs, nothing found")
  fi
done
printf 'fuzz: %s\n' "${summary[@]}"
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: findings in: ${failed[*]}" >&2
  exit 1
fi
