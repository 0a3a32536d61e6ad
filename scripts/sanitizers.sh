#!/usr/bin/env bash
# The unit tests under sanitizers (docs/robustness-input.md):
#   asan  build-asan: AddressSanitizer + UndefinedBehaviorSanitizer, every GoogleTest test (the
#         CLI tests run the sanitized fastrt too) and the fuzz regression replay;
#   tsan  build-tsan: ThreadSanitizer, the threaded renderer and CLI tests.
#   scripts/sanitizers.sh [asan] [tsan]      (default both)
# Only fastrt, fastrt_tests (and fastrt_fuzz_replay) are built. Any report fails the run.
set -euo pipefail
cd "$(dirname "$0")/.."

steps=("$@")
[ ${#steps[@]} -gt 0 ] || steps=(asan tsan)

build() {  # dir sanitizers targets...
  local dir=$1 san=$2
  shift 2
  if [ ! -f "$dir/CMakeCache.txt" ]; then
    # -O1 -g1: quick to build, readable reports; assertions stay on (no NDEBUG).
    cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
          -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DFASTRT_SANITIZE="$san" >/dev/null
  fi
  cmake --build "$dir" --target "$@"
}

# A sanitized program is several times slower: scale the tests' time limits.
export FASTRT_TIME_SCALE=5

for step in "${steps[@]}"; do
  start=$(date +%s)
  case $step in
    asan)
      build build-asan address,undefined fastrt fastrt_tests fastrt_fuzz_replay
      export ASAN_OPTIONS="halt_on_error=1:abort_on_error=1:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1"
      export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
      build-asan/tests/fastrt_tests --gtest_brief=1
      for t in scene_json obj; do
        build-asan/fuzz/fastrt_fuzz_replay "$t" "fuzz/regressions/$t" "fuzz/corpus/$t"
      done
      ;;
    tsan)
      build build-tsan thread fastrt fastrt_tests
      # libtbb.so is not instrumented: TSan misses its synchronisation and reports races in
      # TBB's own header code (tbb::detail::d1::affinity_slot reading execution_data that the
      # library wrote). Suppress races whose frames are in TBB's namespace only.
      printf 'race:tbb::detail::\ncalled_from_lib:libtbb.so.12\nrace:libembree3.so\ncalled_from_lib:libembree3.so.3\n' > build-tsan/tsan.supp
      export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$PWD/build-tsan/tsan.supp"
      build-tsan/tests/fastrt_tests --gtest_brief=1 --gtest_filter='Renderer*:Cli*'
      ;;
    *) echo "sanitizers.sh: unknown step $step (asan, tsan)" >&2; exit 2 ;;
  esac
  echo "sanitizers.sh: $step passed in $(($(date +%s) - start)) s"
done
