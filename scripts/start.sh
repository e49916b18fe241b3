#!/usr/bin/env bash
# README command 1: set up, build the studio's program (only the `optio`
# target: the tests are built by scripts/test.sh), and start the main job.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/setup.sh" --target optio
optio="$root/build/src/cli/optio"
# The studio on the examples: http://127.0.0.1:8080 (extra arguments, e.g. --port 9000, pass through).
exec "$optio" studio "$root/examples" --web-dir "$root/web/dist" "$@"
