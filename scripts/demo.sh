#!/usr/bin/env bash
# Installs dependencies, builds, generates a demo keyframe sequence with known edits, and runs
# git-meshlog on it. Extra arguments go to git-meshlog (e.g. --format=json, --compress).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh --target git-meshlog meshlog-fixtures >/dev/null
rm -rf build/demo
build/meshlog-fixtures build/demo --seed 7 >/dev/null
build/git-meshlog --no-index "$@" build/demo/*.obj
