#!/usr/bin/env bash
# Installs dependencies, builds, makes a demo repository whose commits are generated versions of
# one model with known, injected edits (the commit subjects say what was injected), and runs
# `git meshlog model.obj` in it. Extra arguments go to git meshlog (--oneline, --timeline,
# --format=json, ...). The demo repository is build/demo-repo; nothing else is touched.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh --target git-meshlog meshlog-fixtures >/dev/null
rm -rf build/demo build/demo-repo
build/meshlog-fixtures build/demo --seed 7 --parts 120 --frames 8 >/dev/null
git init -q -b main build/demo-repo
export GIT_CONFIG_NOSYSTEM=1 GIT_AUTHOR_NAME="Demo Modeller" GIT_AUTHOR_EMAIL="demo@example.com"
export GIT_COMMITTER_NAME="$GIT_AUTHOR_NAME" GIT_COMMITTER_EMAIL="$GIT_AUTHOR_EMAIL"
t=1704067200
while IFS=$'\t' read -r frame subject; do
  cp "build/demo/$frame.obj" build/demo-repo/model.obj
  git -C build/demo-repo add model.obj
  GIT_AUTHOR_DATE="@$t +0000" GIT_COMMITTER_DATE="@$t +0000" \
    git -C build/demo-repo commit -q --allow-empty -m "$subject"
  t=$((t + 86400))
done < build/demo/changes.txt
PATH="$PWD/build:$PATH" git -C build/demo-repo meshlog --no-pager "$@" model.obj
