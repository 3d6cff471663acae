#!/usr/bin/env bash
# Installs what fixedgl needs on Debian or Ubuntu, then the package into .venv.
#   scripts/setup.sh          Mesa EGL + software drivers, the package
#   scripts/setup.sh --test   also Xvfb, freeglut and libGLU (the reference), and the test extra
set -euo pipefail
cd "$(dirname "$0")/.."
test_deps=false
[ "${1:-}" = "--test" ] && test_deps=true

pkgs="libegl1 libegl-mesa0 libgl1-mesa-dri libgl1 python3-venv"
# gcc and the Python headers build the optional accelerator (fixedgl/_accel.c)
command -v gcc >/dev/null || pkgs="$pkgs gcc"
py_inc=$(python3 -c 'import sysconfig; print(sysconfig.get_paths()["include"])' 2>/dev/null || true)
[ -f "$py_inc/Python.h" ] || pkgs="$pkgs python3-dev"
$test_deps && pkgs="$pkgs xvfb xauth freeglut3-dev libglu1-mesa"
missing=""
for p in $pkgs; do
    dpkg -s "$p" >/dev/null 2>&1 || missing="$missing $p"
done
if [ -n "$missing" ] && command -v apt-get >/dev/null; then
    sudo=""
    [ "$(id -u)" -ne 0 ] && sudo="sudo"
    echo "installing system packages:$missing" >&2
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq $missing >/dev/null
fi

[ -x .venv/bin/python ] || python3 -m venv .venv
.venv/bin/python -m pip install -q --upgrade pip >/dev/null
if $test_deps; then
    .venv/bin/python -m pip install -q -e '.[test]'
else
    .venv/bin/python -m pip install -q -e .
fi
