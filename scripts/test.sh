#!/usr/bin/env bash
# Set up whatever is missing, then run the tests (GL on Mesa llvmpipe, web pages in headless
# Chromium). Two tiers, chosen by pytest markers (pyproject.toml):
#   bash scripts/test.sh          the fast tier: every test not marked `full` (a few minutes)
#   bash scripts/test.sh --full   every test, then the install check (what CI runs)
# Other arguments go to pytest (e.g. -q, -k NAME, a test file).
set -euo pipefail
cd "$(dirname "$0")/.."
full=0
args=()
for arg in "$@"; do
    if [ "$arg" = "--full" ]; then full=1; else args+=("$arg"); fi
done
SHADERGEN_EXTRA_DEBS="xvfb xauth chromium" bash scripts/setup.sh
tier=(-m "not full")
[ "$full" -eq 1 ] && tier=()
# one worker per core (pytest-xdist): the suite is mostly one-threaded GL and glslang work
# (the tests of one target's composed matrix share one worker, tests/conftest.py);
# SHADERGEN_TEST_JOBS=0 runs it in this process alone
.venv/bin/python -m pytest -n "${SHADERGEN_TEST_JOBS:-auto}" --dist loadgroup "${tier[@]}" \
    ${args[@]+"${args[@]}"}
if [ "$full" -eq 1 ]; then
    bash scripts/install_check.sh
fi
