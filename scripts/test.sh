#!/usr/bin/env bash
# README command 2: the same set-up, then every test: C++ (CTest), web (Vitest),
# browser end-to-end (playwright-core + Debian's chromium), and the fuzzers.
#   scripts/test.sh [--quick]   (--quick skips fuzzing and sanitizer builds)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
quick=0
[ "${1:-}" = "--quick" ] && quick=1
# Each stage prints when it starts and the summary says how long each took, so a
# slow CI run shows where its time went (the whole run must stay well under 30 min).
timings=()
stage_name=""
stage_start=0
stage() {
  [ -n "$stage_name" ] && timings+=("$(printf '%5ds  %s' $((SECONDS - stage_start)) "$stage_name")")
  stage_name="$1"
  stage_start=$SECONDS
  [ -n "$1" ] && echo "== $1 (at ${SECONDS}s)"
  return 0
}
stage "set-up and build"
bash "$root/scripts/setup.sh"  # every target: optio, the tests, the benchmark drivers

status=0
stage "C++ tests (ctest)"
(cd "$root/build" && ctest -j "$(nproc)" --output-on-failure --timeout 600) || status=1

if [ -f "$root/web/package.json" ]; then
  stage "web unit tests (vitest)"
  (cd "$root/web" && npm run --silent test) || status=1
  # The browser suites, as many at a time as there are cores: each starts its own
  # studio on a free port and its own browser profile. Each suite's output is
  # printed whole once it ends, with its time.
  suites=()
  [ -f "$root/web/e2e/run.mjs" ] && suites+=("e2e/run.mjs")
  for suite in "$root"/web/e2e/*.e2e.mjs; do  # one file per feature: web/e2e/<feature>.e2e.mjs
    [ -e "$suite" ] && suites+=("e2e/$(basename "$suite")")
  done
  if [ ${#suites[@]} -gt 0 ]; then
    stage "studio end-to-end (chromium): ${#suites[@]} suites, $(nproc) at a time"
    e2e_logs="$(mktemp -d)"
    printf '%s\n' "${suites[@]}" | (cd "$root/web" && xargs -P "$(nproc)" -I{} sh -c \
      'name=$(basename "$1"); start=$(date +%s); node "$1" --optio "$2" >"$3/$name.log" 2>&1; echo "$? $(( $(date +%s) - start ))" >"$3/$name.rc"' \
      _ {} "$root/build/src/cli/optio" "$e2e_logs")
    for suite in "${suites[@]}"; do
      name="$(basename "$suite")"
      read -r rc seconds <"$e2e_logs/$name.rc" || { rc=1; seconds=0; }
      echo "== studio end-to-end: $name (chromium, ${seconds}s)"
      cat "$e2e_logs/$name.log"
      if [ "$rc" -ne 0 ]; then
        echo "studio end-to-end: $name FAILED (exit $rc)"
        status=1
      fi
    done
    rm -rf "$e2e_logs"
  fi
fi

if [ "$quick" -eq 0 ] && [ -x "$root/fuzz/run.sh" ]; then
  stage "fuzzing"
  bash "$root/fuzz/run.sh" || status=1
fi

stage ""
echo "== time per stage (total ${SECONDS}s)"
printf '%s\n' "${timings[@]}"
if [ "$status" -ne 0 ]; then
  echo "test.sh: FAILED" >&2
fi
exit "$status"
