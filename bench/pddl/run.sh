#!/usr/bin/env bash
# Read+check speed and peak memory of the PDDL reader: the three largest
# benchmark problems, then generated grid problems of about 50 MB (and 100 MB
# with BIG=1). One process per file, so each peak RSS belongs to one file, and
# RUNS processes per file (default 3: the machine is shared; take the median).
# Usage: [RUNS=N] [BIG=1] bench/pddl/run.sh [BUILD_DIR]   (default build-pddl, then build)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-}"
if [[ -z "${build}" ]]; then
  for candidate in "${root}/build-pddl" "${root}/build"; do
    [[ -d "${candidate}" ]] && build="${candidate}" && break
  done
fi
[[ -n "${build}" ]] || { echo "no build directory; configure one with cmake first" >&2; exit 2; }
cmake --build "${build}" --target optio_pddl_bench -j2 >/dev/null
driver="${build}/bench/pddl/optio_pddl_bench"
# The full benchmark set (optional): $OPTIO_BENCHMARKS_DIR, else ../shared/benchmarks.
benchmarks="${OPTIO_BENCHMARKS_DIR:-${root}/../shared/benchmarks}"
scratch="$(mktemp -d)"
trap 'rm -rf "${scratch}"' EXIT

echo "# $(date -u +%Y-%m-%dT%H:%MZ) $(uname -m), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
if [[ -d "${benchmarks}" ]]; then
  # The largest problems of the shared benchmark set, by size.
  while read -r size file; do
    for ((run = 0; run < ${RUNS:-3}; ++run)); do "${driver}" "$(dirname "${file}")/domain.pddl" "${file}"; done
  done < <(find "${benchmarks}" -name 'instance-*.pddl' -printf '%s %p\n' | sort -rn | head -n 3)
else
  echo "# no benchmark set at ${benchmarks} (set OPTIO_BENCHMARKS_DIR): generated problems only"
fi
sizes=(560)                     # 560 x 560 grid: about 54 MB
[[ "${BIG:-0}" == 1 ]] && sizes+=(790)  # about 108 MB
for n in "${sizes[@]}"; do
  "${driver}" --generate "${n}" "${scratch}/grid-${n}.pddl"
  for ((run = 0; run < ${RUNS:-3}; ++run)); do
    "${driver}" "${root}/bench/pddl/grid_domain.pddl" "${scratch}/grid-${n}.pddl"
  done
  rm -f "${scratch}/grid-${n}.pddl"
done
