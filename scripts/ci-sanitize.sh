#!/usr/bin/env bash
# CI step of issue 9 (docs/robustness.md): ONE clang build with AddressSanitizer +
# UndefinedBehaviorSanitizer (INVOC_SANITIZE) and libFuzzer coverage (INVOC_FUZZ) serves both
# purposes:
#   1. the whole CTest suite under the sanitizers (a UBSan finding aborts: -fno-sanitize-recover);
#   2. each fuzz target of tests/fuzz for INVOC_FUZZ_SECONDS (default 60) on its seed corpus and
#      regression inputs. A crash, sanitizer report, leak, unexpected exception, input slower
#      than 10 s or beyond 2 GiB fails the step; the input is left in
#      build-asan/fuzz/<target>/artifacts/ — fix the bug and commit the input as
#      tests/fuzz/regressions/<target>/<name>.
# .ci/run calls this before the main build, so that the README's CTest summary ends the log.
#
#   scripts/ci-sanitize.sh                        # build, tests, fuzz
#   INVOC_FUZZ_SECONDS=600 INVOC_FUZZ_SEED=0 scripts/ci-sanitize.sh # a longer, random fuzz run
#   INVOC_SANITIZE_STEPS=fuzz scripts/ci-sanitize.sh   # only build + fuzz (or: tests)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
BUILD=${INVOC_ASAN_BUILD:-build-asan}
SECONDS_PER_TARGET=${INVOC_FUZZ_SECONDS:-60}
# A fixed seed makes the CI fuzz run reproducible: the same mutations of the committed corpus in
# the same order, so a run that passed before a commit passes after it unless the code changed
# (a new finding then belongs to the change). Longer exploratory runs take another seed:
#   INVOC_FUZZ_SEED=0 INVOC_FUZZ_SECONDS=600 scripts/ci-sanitize.sh   (0: libFuzzer picks one)
SEED=${INVOC_FUZZ_SEED:-20261216}
STEPS=${INVOC_SANITIZE_STEPS:-tests fuzz}
TARGETS=(problem_file_fuzz model_file_fuzz urdf_fuzz cluster_file_fuzz pipeline_file_fuzz
         synth_file_fuzz transfer_file_fuzz csv_fuzz tum_kitchen_fuzz)

# -gline-tables-only: a sanitizer report needs file:line in its stack, not full debug info, which
# only makes compiling and linking the instrumented tests slower.
cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -gline-tables-only -DNDEBUG" \
  -DCMAKE_CXX_COMPILER=clang++-14 -DINVOC_SANITIZE=ON -DINVOC_FUZZ=ON \
  -DINVOC_BUILD_BENCHMARKS=OFF -DINVOC_WERROR=ON -DINVOC_PYTHON=OFF
cmake --build "$BUILD"

# Leaks are findings too (LeakSanitizer; the suite needs no suppressions).
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

if [[ " $STEPS " == *" tests "* ]]; then
  echo "ci-sanitize: CTest under ASan + UBSan"
  # Excluded: the MPI runs (the sweep's and the bootstrap's). The MPI plugin is dlopen'd with RTLD_DEEPBIND (solvers/sweep.cc: it
  # must bind to OpenMPI while MUMPS keeps its stub MPI), which the sanitizer runtime refuses
  # (google/sanitizers#611); the main build runs it. And the golden-output test: its
  # expectations are the gcc build's numbers before the re-cut (tests/data/golden), and clang's
  # round-off differs beyond its 1e-8 relative tolerance on values that are round-off themselves
  # (a transfer's goal error of 2.12e-9 mm came out 2.12e-9 ± 0.3 %); the main (gcc) build runs
  # it; the CLI, hostile and fault tests still run every command under the sanitizers here.
  ctest --test-dir "$BUILD" --output-on-failure -j2 --timeout 1800 \
        -E '^app\.SweepCli\.MpiRanks|^app\.IdentifyCli\.BootstrapOnMpiRanks|^app\.Cases/GoldenCli\.'
  # Not built here: the Python module (an instrumented extension needs the sanitizer runtime
  # preloaded into an uninstrumented /usr/bin/python3; the main build runs its tests).
  # The whole suite took 5 min 14 s here (2 cores shared with other builds), the slowest test
  # 100 s: nothing else needs excluding.
fi

if [[ " $STEPS " == *" fuzz "* ]]; then
  for t in "${TARGETS[@]}"; do
    work="$BUILD/fuzz/$t"
    mkdir -p "$work/corpus" "$work/artifacts"
    inputs=("$work/corpus" "tests/fuzz/corpus/$t")  # new inputs go to the first (scratch) one
    [ -d "tests/fuzz/regressions/$t" ] && inputs+=("tests/fuzz/regressions/$t")
    echo "ci-sanitize: fuzzing $t for ${SECONDS_PER_TARGET} s"
    # -rss_limit_mb: a size taken from the input must not exhaust memory; -timeout: per input.
    "$BUILD/tests/fuzz/$t" -max_total_time="$SECONDS_PER_TARGET" -seed="$SEED" -rss_limit_mb=2048 \
      -timeout=10 -max_len=65536 -print_final_stats=1 -artifact_prefix="$work/artifacts/" \
      "${inputs[@]}" 2>"$work/log.txt" || {
        tail -n 60 "$work/log.txt"
        echo "ci-sanitize: $t found a bug; the input is in $work/artifacts/" >&2
        exit 1
      }
    grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb|^#[0-9]+.*DONE" "$work/log.txt" \
      | tr '\n' ' '
    echo
  done
fi
echo "ci-sanitize: done"
