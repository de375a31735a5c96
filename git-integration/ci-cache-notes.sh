#!/bin/sh
# git-meshlog: share the keyframe cache through git notes, so one CI run computes a model's
# history and everyone else reads it warm. Run in a CI job after checkout, with push rights;
# MODEL is the model's path.
#
#   fetch-depth 0 (the whole history), then:
#     sh git-integration/ci-cache-notes.sh models/part.stl
#
# Developers then take it with:
#     git fetch origin refs/notes/meshlog:refs/notes/meshlog && git meshlog cache --import
set -eu
MODEL=$1
# Start from what earlier jobs pushed (none the first time), so their entries are kept.
git fetch origin refs/notes/meshlog:refs/notes/meshlog 2>/dev/null || true
git meshlog cache --import
git meshlog cache --export -- "$MODEL"
git push origin refs/notes/meshlog
