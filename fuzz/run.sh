#!/usr/bin/env bash
# Builds every fuzz/<name>_fuzzer.cpp (and fuzz/server_handler.cpp, the studio's
# HTTP handler) with clang (ASan+UBSan+libFuzzer) in build-fuzz/, replays the
# saved crash files fuzz/regressions/<name>/*, then fuzzes each target from its
# seed corpus fuzz/corpus/<name>/ (pddl_reader 60 s, the others, wire_protocol among them, 25 s;
# server_handler, usecase_reader, schedule_reader and service_config 15 s), as many at a time
# as there are cores. Exits non-zero if any target crashed.
# Override the durations with FUZZ_SECONDS=N (all targets).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${root}/build-fuzz"
jobs="${FUZZ_BUILD_JOBS:-2}"

CC=clang CXX=clang++ cmake -S "${root}" -B "${build}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DOPTIO_BUILD_FUZZ=ON -DOPTIO_BUILD_TESTS=OFF -DOPTIO_BUILD_BENCH=OFF \
  -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer" >/dev/null

names=()
for source in "${root}"/fuzz/*_fuzzer.cpp; do
  [[ -e "${source}" ]] || continue
  base="$(basename "${source}" .cpp)"
  names+=("${base%_fuzzer}")
done
[[ -e "${root}/fuzz/server_handler.cpp" ]] && names+=("server_handler")
if [[ ${#names[@]} -eq 0 ]]; then
  echo "fuzz: no *_fuzzer.cpp targets" >&2
  exit 0
fi

targets=()
for name in "${names[@]}"; do targets+=("${name}_fuzzer"); done
echo "fuzz: building ${targets[*]} in ${build} (log: ${build}/build.log)"
if ! cmake --build "${build}" --target "${targets[@]}" -j"${jobs}" >"${build}/build.log" 2>&1; then
  grep -E "error|Error" -A3 "${build}/build.log" | head -n 60 >&2
  echo "fuzz: build failed; see ${build}/build.log" >&2
  exit 1
fi

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"

# One target: replay its saved crashes, then fuzz it. Non-zero on a crash.
fuzz_one() {
  local name="$1" binary regressions seconds seeds work artifacts
  binary="$(find "${build}/fuzz" -maxdepth 2 -type f -name "${name}_fuzzer" | head -n 1)"
  if [[ -z "${binary}" ]]; then
    echo "fuzz: ${name}_fuzzer was not built" >&2
    return 1
  fi
  regressions="${root}/fuzz/regressions/${name}"
  if compgen -G "${regressions}/*" >/dev/null; then
    echo "fuzz: ${name}: replaying $(ls "${regressions}" | wc -l) regression case(s)"
    "${binary}" -runs=1 "${regressions}"/* >"${build}/${name}.regressions.log" 2>&1 || {
      echo "fuzz: ${name}: a regression case crashes again; see ${build}/${name}.regressions.log" >&2
      tail -n 40 "${build}/${name}.regressions.log" >&2
      return 1
    }
  fi
  seconds="${FUZZ_SECONDS:-}"
  if [[ -z "${seconds}" ]]; then
    case "${name}" in
      pddl_reader) seconds=60 ;;
      server_handler | usecase_reader | schedule_reader | service_config) seconds=15 ;;
      *) seconds=25 ;;
    esac
  fi
  seeds="${root}/fuzz/corpus/${name}"
  work="${build}/corpus/${name}"          # new inputs go here, never into the committed seeds
  artifacts="${build}/artifacts/${name}/"
  mkdir -p "${work}" "${artifacts}"
  local corpus_dirs=("${work}")
  [[ -d "${seeds}" ]] && corpus_dirs+=("${seeds}")
  echo "fuzz: ${name}: ${seconds} s from ${seeds}"
  if ! "${binary}" -max_total_time="${seconds}" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
      -print_final_stats=1 -artifact_prefix="${artifacts}" "${corpus_dirs[@]}" >"${build}/${name}.log" 2>&1; then
    echo "fuzz: ${name}: CRASH; the input is in ${artifacts} (copy it to fuzz/regressions/${name}/)" >&2
    tail -n 60 "${build}/${name}.log" >&2
    return 1
  fi
  grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb" "${build}/${name}.log" | sed "s/^/fuzz: ${name}: /" || true
}

# As many targets at a time as there are cores (FUZZ_JOBS=N to change): each
# fuzzes on one core. Each writes its outcome to a file, read once all ended.
parallel="${FUZZ_JOBS:-$(nproc)}"
outcomes="$(mktemp -d)"
for name in "${names[@]}"; do
  while [[ "$(jobs -rp | wc -l)" -ge "${parallel}" ]]; do wait -n || true; done
  ( if fuzz_one "${name}"; then outcome=0; else outcome=1; fi; echo "${outcome}" >"${outcomes}/${name}" ) &
done
wait || true
status=0
for name in "${names[@]}"; do
  if [[ "$(cat "${outcomes}/${name}" 2>/dev/null || echo 1)" != 0 ]]; then
    echo "fuzz: ${name}: FAILED" >&2
    status=1
  fi
done
rm -rf "${outcomes}"
exit "${status}"
