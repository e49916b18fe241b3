#!/usr/bin/env bash
# Sanitizer run of the threaded parts: configure a sanitizer build, build the
# executor and robot test suites (and the optio program they start), run them.
#   scripts/sanitize.sh [address|thread] [REGEX]
#     address  ASan + UBSan (default)      thread  TSan
#     REGEX    passed to ctest -R, inside the executor, robot and robot_links suites (default: all)
# Build folder: build-<mode>/ (override with OPTIO_SANITIZE_BUILD=DIR); jobs: OPTIO_JOBS (default 2).
# Not part of scripts/test.sh: two extra builds cost too much CI time.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
mode="${1:-address}"
regex="${2:-.}"
case "$mode" in
  address | thread) ;;
  *)
    echo "sanitize.sh: mode must be address or thread (got '$mode')" >&2
    exit 2
    ;;
esac
build="${OPTIO_SANITIZE_BUILD:-$root/build-$mode}"
jobs="${OPTIO_JOBS:-2}"

cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DOPTIO_SANITIZE="$mode" >/dev/null
cmake --build "$build" --target test_executor test_robot test_robot_links optio -j "$jobs"

# Findings fail the test that triggers them; UBSan stops at the first report.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export TSAN_OPTIONS="halt_on_error=0:second_deadlock_stack=1:exitcode=66"
cd "$build"
ctest -L '^(executor|robot|robot_links)$' -R "$regex" --output-on-failure --timeout 600 -j "$jobs"
