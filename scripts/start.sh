#!/usr/bin/env bash
# README command 1: set up, build, and start the main job.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/setup.sh"
optio="$root/build/src/cli/optio"
if "$optio" studio --help >/dev/null 2>&1; then
  exec "$optio" studio "$root/examples" "$@"
fi
# Until the studio exists: check the examples' generated PDDL.
exec "$optio" --help
