#!/usr/bin/env bash
# Fuzzes the scene loaders with libFuzzer for a bounded time (docs/robustness.md).
#   scripts/fuzz.sh [SECONDS_PER_TARGET] [TARGET...]     targets: scene_json scene_tachyon scene_ac3d obj (default all)
# Builds the targets with clang++ (-fsanitize=fuzzer,address,undefined) in build-fuzz (or
# $FASTRT_FUZZ_BUILD_DIR), seeds them from fuzz/corpus, tests/scenes/{good,bad} and scenes/,
# and grows build-fuzz/corpus/<target>. A crash, leak, timeout or sanitizer report is copied
# to fuzz/regressions/<target>/ (replayed by ctest fuzz_replay.<target>) and the script fails.
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=${1:-60}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(scene_json scene_tachyon scene_ac3d obj)
build=${FASTRT_FUZZ_BUILD_DIR:-build-fuzz}

command -v clang++ >/dev/null || { echo "fuzz.sh: needs clang++ and libFuzzer (apt-get install clang libclang-rt-14-dev)" >&2; exit 1; }
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S . -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
        -DFASTRT_FUZZ=ON -DFASTRT_BUILD_TESTS=OFF -DFASTRT_NATIVE=OFF >/dev/null
fi
cmake --build "$build" --target "${targets[@]/#/fuzz_}"

status=0
for t in "${targets[@]}"; do
  case $t in
    scene_json) seeds=(tests/scenes/good/*.json tests/scenes/bad/*.json scenes/*.json) ;;
    scene_tachyon) seeds=(tests/bad_tachyon/*.dat) ;;
    scene_ac3d) seeds=(tests/bad_ac3d/*.ac tests/scenes/tachyon_features/*.ac) ;;
    obj) seeds=(tests/scenes/good/*.obj tests/scenes/bad/*.obj) ;;
    *) echo "fuzz.sh: unknown target $t" >&2; exit 2 ;;
  esac
  work="$build/corpus/$t"
  artifacts="$build/artifacts/$t"
  mkdir -p "$work" "$artifacts" "$build/seeds/$t"
  cp -f "${seeds[@]}" "$build/seeds/$t/"
  dirs=("$work")
  [ -d "fuzz/corpus/$t" ] && dirs+=("fuzz/corpus/$t")
  [ -d "fuzz/regressions/$t" ] && dirs+=("fuzz/regressions/$t")
  dirs+=("$build/seeds/$t")
  echo "fuzz.sh: $t for ${seconds}s"
  # -max_len bounds the inputs (the 10^5-deep nesting seed is cut, which keeps it hostile);
  # -timeout and -rss_limit_mb turn hangs and memory blow-ups into findings.
  if ! nice "$build/fuzz/fuzz_$t" -max_total_time="$seconds" -max_len=16384 -timeout=10 \
         -rss_limit_mb=2048 -print_final_stats=1 -dict="fuzz/$t.dict" \
         -artifact_prefix="$artifacts/" "${dirs[@]}" \
         2>"$build/fuzz-$t.log"; then
    status=1
  fi
  grep -E '^(stat::|Done|#[0-9]+.*DONE)' "$build/fuzz-$t.log" || true
  shopt -s nullglob
  for a in "$artifacts"/crash-* "$artifacts"/leak-* "$artifacts"/timeout-* "$artifacts"/oom-*; do
    mkdir -p "fuzz/regressions/$t"
    cp -n "$a" "fuzz/regressions/$t/"
    echo "fuzz.sh: $t: finding $(basename "$a") kept in fuzz/regressions/$t/" >&2
    status=1
  done
  shopt -u nullglob
  [ $status -eq 0 ] || tail -n 40 "$build/fuzz-$t.log" >&2
done
exit $status
