#!/usr/bin/env bash
# Install what building softgl (argument "build"), benchmarking it against
# Mesa ("bench") or testing it ("test") needs on Debian: the packages below,
# for "test" also every tests/*/DEPENDENCIES list and PyOpenGL from PyPI.
# As root it installs; otherwise it prints the exact commands and installs
# nothing.
set -euo pipefail
cd "$(dirname "$0")/.."
what=${1:-build}

build_pkgs=(cmake ninja-build gcc g++ make pkg-config python3 libpng-dev libx11-dev libxext-dev)
test_pkgs=(googletest libgtest-dev libosmesa6 libosmesa6-dev mesa-common-dev libgl1-mesa-dri
           libglu1-mesa libglu1-mesa-dev python3-pip valgrind)
bench_pkgs=(libosmesa6 libosmesa6-dev mesa-common-dev libgl1-mesa-dri)
# Only for bench/run.sh itself, not the tests: its chart (matplotlib),
# --callgrind (valgrind) and --gears (Xvfb, glxgears).
bench_run_pkgs=(python3-matplotlib valgrind xvfb mesa-utils)
pkgs=("${build_pkgs[@]}")
if [ "$what" = bench ]; then pkgs+=("${bench_pkgs[@]}" "${bench_run_pkgs[@]}"); fi
if [ "$what" = test ]; then
  pkgs+=("${test_pkgs[@]}" "${bench_pkgs[@]}")
  for f in tests/*/DEPENDENCIES; do
    [ -f "$f" ] || continue
    while read -r p; do
      p=${p%%#*}; p=$(echo "$p" | tr -d '[:space:]')
      [ -n "$p" ] && pkgs+=("$p")
    done < "$f"
  done
fi

missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
need_pyopengl=0
if [ "$what" = test ] && ! python3 -c "import OpenGL" 2>/dev/null; then need_pyopengl=1; fi

if [ ${#missing[@]} -eq 0 ] && [ $need_pyopengl -eq 0 ]; then exit 0; fi
if [ "$(id -u)" -ne 0 ]; then
  echo "softgl needs these; run as root (or with sudo):" >&2
  [ ${#missing[@]} -gt 0 ] && echo "  apt-get install -y ${missing[*]}" >&2
  [ $need_pyopengl -eq 1 ] && echo "  python3 -m pip install PyOpenGL" >&2
  exit 1
fi
if [ ${#missing[@]} -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq || true
  apt-get install -y -qq "${missing[@]}"
fi
if [ $need_pyopengl -eq 1 ]; then
  python3 -m pip install -q PyOpenGL || python3 -m pip install -q --break-system-packages PyOpenGL
fi
