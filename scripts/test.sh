#!/usr/bin/env bash
# The project's one test command (README; .ci/run calls exactly this):
#
#   bash scripts/test.sh                        # everything, as CI runs it
#   GELNET_SANITIZERS=0 bash scripts/test.sh    # skip the sanitizer builds
#
# Phases, each timed, all run even when an earlier one fails (a summary at
# the end; the exit status is non-zero if any failed):
#   1. scripts/setup.sh: installs missing Debian packages, builds build/.
#   2. ctest in build/, every label (unit, cli, regression, statistical,
#      scripts, docs, readme, paper, slurm).
#   3. build-asan (GELNET_SANITIZE=address,undefined, RelWithDebInfo): the
#      unit test binaries only, then `ctest -L unit` with any ASan, LSan or
#      UBSan report fatal.
#   4. build-tsan (GELNET_SANITIZE=thread): the binaries whose tests run more
#      than one thread (THREADED in tests/CMakeLists.txt: target
#      threaded_tests), then `ctest -L unit` there (only those binaries are
#      built) with any TSan report fatal.
# Only gelnet's code is instrumented (Ceres, glog, CHOLMOD, BLAS are
# Debian's); cmake/tsan_suppressions.txt lists the false positives this
# causes, third-party frames only. ccache is used when installed, never
# required.
set -euo pipefail
cd "$(dirname "$0")/.."

jobs=$(nproc)
sanitizers=${GELNET_SANITIZERS:-1}
launcher=()
if command -v ccache > /dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi

# Any sanitizer report fails the test that produced it. These are exported
# for the builds too: gtest_discover_tests runs each binary when it is built.
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:check_initialization_order=1:strict_init_order=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:report_error_type=1"
# cmake/tsan_suppressions.txt: third-party false positives only (libgomp).
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$PWD/cmake/tsan_suppressions.txt"

summary=()
failures=0

# run_phase NAME COMMAND...: runs, times and records one phase.
run_phase() {
  local name=$1
  shift
  local start=$SECONDS status=ok
  echo "=== test.sh: $name"
  if ! "$@"; then
    status=FAILED
    failures=$((failures + 1))
  fi
  local seconds=$((SECONDS - start))
  summary+=("$(printf '  %-44s %-7s %3dm%02ds' "$name" "$status" \
    $((seconds / 60)) $((seconds % 60)))")
  [ "$status" = ok ]
}

skip_phase() {
  summary+=("$(printf '  %-44s %-7s' "$1" "skipped")")
}

# sanitizer_build DIR SANITIZE TARGET: configures DIR and builds TARGET.
sanitizer_build() {
  local dir=$1 sanitize=$2 target=$3
  mkdir -p "$dir"
  local log="$dir/build.log"
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DGELNET_SANITIZE="$sanitize" "${launcher[@]}" > "$log" 2>&1 || {
    cat "$log"
    echo "test.sh: configuring $dir failed" >&2
    return 1
  }
  echo "test.sh: building $dir --target $target (log: $log)"
  cmake --build "$dir" -j "$jobs" --target "$target" >> "$log" 2>&1 || {
    grep -E "error|Error|ERROR|SUMMARY" -A8 "$log" | head -120
    echo "test.sh: building $dir failed; full log in $log" >&2
    return 1
  }
}

start_all=$SECONDS
if ! run_phase "setup.sh (packages, build/)" bash scripts/setup.sh; then
  echo "test.sh: setup failed, nothing to test" >&2
  printf '%s\n' "${summary[@]}"
  exit 1
fi
run_phase "ctest build/ (every label)" \
  ctest --test-dir build --output-on-failure || true

if [ "$sanitizers" = 0 ]; then
  skip_phase "ASan+UBSan (GELNET_SANITIZERS=0)"
  skip_phase "TSan (GELNET_SANITIZERS=0)"
else
  if run_phase "build-asan (address,undefined; unit_tests)" \
      sanitizer_build build-asan address,undefined unit_tests; then
    run_phase "ctest build-asan -L unit" \
      ctest --test-dir build-asan -L unit --output-on-failure --no-tests=error -j "$jobs" || true
  else
    skip_phase "ctest build-asan -L unit"
  fi
  if run_phase "build-tsan (thread; threaded_tests)" \
      sanitizer_build build-tsan thread threaded_tests; then
    run_phase "ctest build-tsan -L unit (threaded tests)" \
      ctest --test-dir build-tsan -L unit --output-on-failure --no-tests=error -j "$jobs" || true
  else
    skip_phase "ctest build-tsan -L unit (threaded tests)"
  fi
fi

total=$((SECONDS - start_all))
echo
echo "=== test.sh summary"
printf '%s\n' "${summary[@]}"
printf '  %-44s %-7s %3dm%02ds\n' "total" "" $((total / 60)) $((total % 60))
if [ "$failures" -gt 0 ]; then
  echo "test.sh: FAILED ($failures phase(s))"
  exit 1
fi
echo "test.sh: all passed"
