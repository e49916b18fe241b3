#!/usr/bin/env bash
# Idempotent set-up for a fresh Debian 12 machine: installs only what is
# missing (apt, then npm for the studio), then configures and builds Optio:
# every target (tests, benchmarks), or with --target only the ones named
# (scripts/start.sh builds just `optio`, the program the studio runs).
#   scripts/setup.sh [--build-dir DIR] [--build-type Release|Debug|RelWithDebInfo] [--target NAME]...
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="$root/build"
build_type="Release"
targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --build-dir) build_dir="$2"; shift 2 ;;
    --build-type) build_type="$2"; shift 2 ;;
    --target) targets+=(--target "$2"); shift 2 ;;
    *) echo "setup.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
done

# Build tools and libraries (Debian 12 package names).
packages=(
  build-essential cmake pkg-config git
  libgtest-dev libgmock-dev libbenchmark-dev
  nlohmann-json3-dev libyaml-cpp-dev libcli11-dev libfmt-dev libspdlog-dev
  libcpp-httplib-dev libsqlite3-dev sqlite3 libssl-dev
  libhowardhinnant-date-dev tzdata
  mosquitto mosquitto-clients libmosquitto-dev
  libzeroc-ice-dev zeroc-ice-compilers
  clang libclang-rt-14-dev
  chromium
  python3 python3-paho-mqtt
  nodejs
)
missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
# Debian's nodejs may come without npm (NodeSource's includes it).
if ! command -v npm >/dev/null 2>&1; then
  DEBIAN_FRONTEND=noninteractive ${sudo_cmd:-} apt-get install -y -qq --no-install-recommends npm
fi

# The studio's web app: exact versions from the committed lock file.
if [ -f "$root/web/package-lock.json" ]; then
  if [ ! -d "$root/web/node_modules" ] || [ "$root/web/package-lock.json" -nt "$root/web/node_modules/.package-lock.json" ]; then
    (cd "$root/web" && npm ci --no-audit --no-fund --loglevel=error)
  fi
  (cd "$root/web" && npm run --silent build)
fi

cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE="$build_type" >/dev/null
cmake --build "$build_dir" -j "$(nproc)" "${targets[@]}"
