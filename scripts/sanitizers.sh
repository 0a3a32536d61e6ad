#!/usr/bin/env bash
# The unit tests under sanitizers (docs/robustness.md):
#   asan  build-asan: AddressSanitizer + UndefinedBehaviorSanitizer, every GoogleTest test (the
#         CLI tests run the sanitized fastrt too) and the fuzz regression replay;
#   tsan  build-tsan: ThreadSanitizer, the threaded renderer and CLI tests (Renderer.*, Cli.*).
#   scripts/sanitizers.sh [asan] [tsan]      (default both)
# Only fastrt and the tests run are built (fastrt_tests and fastrt_fuzz_replay for ASan,
# fastrt_threaded_tests for TSan). Any report fails the run.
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

# The GoogleTest binary "$@" in one shard per core at once (ctest already runs these tests
# side by side, so they share no files): the sanitized suite is CI's longest step. Each shard's
# output is kept and shown when it fails.
run_sharded() {
  local shards pids=() rc=0 i
  shards=$(nproc)
  for ((i = 0; i < shards; i++)); do
    GTEST_TOTAL_SHARDS=$shards GTEST_SHARD_INDEX=$i "$@" >"$out/shard-$i.log" 2>&1 &
    pids+=($!)
  done
  for i in "${!pids[@]}"; do
    if ! wait "${pids[$i]}"; then
      rc=1
      cat "$out/shard-$i.log"
    else
      tail -n 2 "$out/shard-$i.log"
    fi
  done
  return $rc
}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

for step in "${steps[@]}"; do
  start=$(date +%s)
  case $step in
    asan)
      build build-asan address,undefined fastrt fastrt_tests fastrt_fuzz_replay
      export ASAN_OPTIONS="halt_on_error=1:abort_on_error=1:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1"
      export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
      run_sharded build-asan/tests/fastrt_tests --gtest_brief=1
      for t in scene_json scene_tachyon scene_ac3d obj; do
        build-asan/fuzz/fastrt_fuzz_replay "$t" "fuzz/regressions/$t" "fuzz/corpus/$t"
      done
      ;;
    tsan)
      build build-tsan thread fastrt fastrt_threaded_tests
      # libtbb.so and libembree3.so are not instrumented, so TSan misses their synchronisation
      # and their memory reuse: it reports races inside TBB's header code (top frame TBB's:
      # race_top), on TBB's stack-reused wait nodes and tree folding, and on the body copies
      # that TBB keeps in task objects it recycles without TSan seeing a free (start_for). The
      # last one has every render-thread access under it, so races inside parallel_for bodies
      # are not checked here: the render code writes only disjoint pixels of its own row, and
      # bit-identical images for 1, 2 and 3 threads (Renderer and Cli tests) are its check.
      # What TSan still checks: everything outside TBB task bodies (the progress bar's drawing,
      # the stats merge, the film, FrameJob, the callers' hand-offs). Embree calls Accel's
      # memory monitor from threads it starts after the counters are made: that hand-off is
      # inside libembree3 too (monitor_memory).
      printf '%s\n' 'race_top:tbb::detail::' 'race_top:oneapi/tbb/' \
        'race:tbb::detail::d1::node::node' 'race:tbb::detail::d1::wait_node' \
        'race:tbb::detail::d1::fold_tree' 'race:tbb::detail::d1::start_for' \
        'called_from_lib:libtbb.so.12' 'called_from_lib:libembree3.so.3' \
        'race:fastrt::Accel::monitor_memory' > build-tsan/tsan.supp
      export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:ignore_noninstrumented_modules=1:suppressions=$PWD/build-tsan/tsan.supp"
      run_sharded build-tsan/tests/fastrt_threaded_tests --gtest_brief=1
      ;;
    *) echo "sanitizers.sh: unknown step $step (asan, tsan)" >&2; exit 2 ;;
  esac
  echo "sanitizers.sh: $step passed in $(($(date +%s) - start)) s"
done
