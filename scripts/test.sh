#!/usr/bin/env bash
# Runs the test suite of an existing build/ (README.md's second command); .ci/run runs this too.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
ctest --test-dir build --output-on-failure -j2
