#!/usr/bin/env bash
# The HTML page's browser tests: installs puppeteer-core (the version package-lock.json pins)
# into <work>/node_modules when missing, then runs <test>.cjs against Debian's chromium.
# usage: run.sh <git-meshlog binary> <work folder under build/> <test>.cjs
# Exits 77 (CTest's skip) when node, npm or chromium is not installed.
set -euo pipefail
binary=$1 work=$2 test=$3
here=$(cd "$(dirname "$0")" && pwd)
for tool in node npm chromium; do
  command -v "$tool" >/dev/null || { echo "skipped: $tool is not installed (scripts/install-deps.sh)"; exit 77; }
done
mkdir -p "$work"
# One install per lock file; a failed or half install is redone.
if ! cmp -s "$here/package-lock.json" "$work/package-lock.json" ||
   [ ! -f "$work/node_modules/puppeteer-core/package.json" ]; then
  lock="$work/.install-lock"
  exec 9>"$lock"
  flock 9
  if ! cmp -s "$here/package-lock.json" "$work/package-lock.json" ||
     [ ! -f "$work/node_modules/puppeteer-core/package.json" ]; then
    rm -rf "$work/node_modules" "$work/package-lock.json"
    cp "$here/package.json" "$here/package-lock.json" "$work/"
    (cd "$work" && npm ci --no-audit --no-fund --loglevel=error)
  fi
  flock -u 9
fi
NODE_PATH="$work/node_modules" MESHLOG_BINARY="$binary" MESHLOG_WORK="$work" \
  exec node "$here/$test"
