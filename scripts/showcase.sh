#!/usr/bin/env bash
# Set up whatever is missing, then render the built-in showcase (the main job).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
exec .venv/bin/shadergen render -o "${1:-showcase.png}" "${@:2}"
