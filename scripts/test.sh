#!/usr/bin/env bash
# Runs the whole test suite, accelerated and then with FIXEDGL_ACCEL=0: installs what it
# needs, starts Xvfb when there is no display.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh --test
if [ -z "${DISPLAY:-}" ]; then
    display=":$((90 + RANDOM % 9))"
    Xvfb "$display" -screen 0 1280x1024x24 -nolisten tcp >/dev/null 2>&1 &
    xvfb_pid=$!
    trap 'kill $xvfb_pid 2>/dev/null || true' EXIT
    export DISPLAY="$display"
    for _ in $(seq 50); do
        [ -e "/tmp/.X11-unix/X${display#:}" ] && break
        sleep 0.1
    done
fi
# twice: the compiled accelerator (fixedgl/_accel.c), then its pure-Python fallback
.venv/bin/python -c "import fixedgl._accel" 2>/dev/null || echo "note: fixedgl._accel not built (no C compiler?): both runs use the Python forms" >&2
.venv/bin/python -m pytest -q "$@"
FIXEDGL_ACCEL=0 .venv/bin/python -m pytest -q "$@"
