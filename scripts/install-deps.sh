#!/usr/bin/env bash
# Installs the build and test dependencies of git-meshlog from Debian's archive.
# Idempotent: packages already present are left alone and apt-get is not called.
#   --sanitizers  also Debian's clang 14 and its runtimes (ASan, UBSan, libFuzzer), for
#                 scripts/test-sanitizers.sh and scripts/fuzz.sh
set -euo pipefail
packages=(build-essential cmake git libgit2-dev libassimp-dev libeigen3-dev libopenmesh-dev
          libfmt-dev libpng-dev catch2 scdoc bash-completion zsh git-lfs chromium)
# The browser tests drive chromium with puppeteer-core from npm; Node (18 or newer) and npm come
# from Debian's archive unless some Node is there already.
command -v node >/dev/null && command -v npm >/dev/null || packages+=(nodejs npm)
if [ "${1:-}" = "--sanitizers" ]; then packages+=(clang-14 libclang-rt-14-dev); fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then exit 0; fi
if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; else SUDO=; fi
echo "installing: ${missing[*]}" >&2
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
