#!/usr/bin/env bash
# One-time (idempotent) set-up on a fresh machine: libclang for fmi-sys's bindgen, and a Python
# virtual environment (.venv) with the pinned packages of requirements.txt. Re-running it is
# cheap: each step is skipped when already done.
set -euo pipefail
cd "$(dirname "$0")/.."

as_root() { if [ "$(id -u)" = 0 ]; then "$@"; else sudo "$@"; fi; }

# libclang: fmi-sys runs bindgen over the FMI 2.0 headers at build time.
if ! ldconfig -p | grep -q 'libclang\(-[0-9.]*\)\?\.so'; then
    echo "setup: installing libclang (Debian packages libclang1-14, libclang-common-14-dev)"
    as_root apt-get update -qq
    DEBIAN_FRONTEND=noninteractive as_root apt-get install -y -qq libclang1-14 libclang-common-14-dev >/dev/null
fi

# Python virtual environment with pinned packages (fmpy, libcosimpy, pytest, ...).
if [ -f requirements.txt ]; then
    stamp=.venv/.requirements.sha256
    want=$(sha256sum requirements.txt | cut -d' ' -f1)
    if [ ! -x .venv/bin/python ] || [ "$(cat "$stamp" 2>/dev/null)" != "$want" ]; then
        echo "setup: creating .venv from requirements.txt"
        python3 -m venv .venv
        .venv/bin/python -m pip install -q --disable-pip-version-check -r requirements.txt
        echo "$want" > "$stamp"
    fi
fi
