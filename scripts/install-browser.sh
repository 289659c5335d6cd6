#!/usr/bin/env bash
# What `make review-check` (scripts/review_check.py) needs outside the venv: Debian's Chromium and
# Xvfb, the virtual screen its window renders on (a --headless Chromium draws the Rerun viewer
# blank on these machines). Installs with apt-get only what is missing; idempotent.
#
#   scripts/install-browser.sh          # as root, or with sudo on the PATH
set -euo pipefail

missing=()
[ -x /usr/bin/chromium ] || missing+=(chromium)
command -v Xvfb >/dev/null 2>&1 || missing+=(xvfb)
if [ ${#missing[@]} -eq 0 ]; then
    exit 0
fi

sudo=()
if [ "$(id -u)" != 0 ]; then
    command -v sudo >/dev/null 2>&1 || { echo "install-browser: ${missing[*]} missing; run as root to apt-get install them" >&2; exit 1; }
    sudo=(sudo)
fi
echo "install-browser: apt-get install ${missing[*]}" >&2
"${sudo[@]}" apt-get update -q
DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -q "${missing[@]}"
