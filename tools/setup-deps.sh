#!/usr/bin/env bash
# Install what building softgl (argument "build"), benchmarking it against
# Mesa ("bench") or testing it ("test") needs on Debian: the packages below,
# for "test" also every tests/*/DEPENDENCIES list (Debian packages) and the
# PyPI packages of every tests/*/PIP_DEPENDENCIES list ("pip-name module"
# per line; installed with pip when the module does not import).
# As root it installs; otherwise it prints the exact commands and installs
# nothing.
set -euo pipefail
cd "$(dirname "$0")/.."
what=${1:-build}

build_pkgs=(cmake ninja-build gcc g++ make pkg-config python3 libpng-dev libx11-dev libxext-dev libegl-dev
            libgles-dev libglvnd-dev)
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
pip_missing=()
if [ "$what" = test ]; then
  for f in tests/*/PIP_DEPENDENCIES; do
    [ -f "$f" ] || continue
    while read -r name module _; do
      name=${name%%#*}
      [ -n "$name" ] || continue
      python3 -c "import $module" 2>/dev/null || pip_missing+=("$name")
    done < "$f"
  done
fi

# Source distributions some tests run unmodified programs from
# (tests/*/PIP_SOURCES: "name==version" per line), unpacked once into
# ${XDG_CACHE_HOME:-$HOME/.cache}/softgl/sources/<name>-<version>; tests
# that need one skip when it is not there. Downloading needs no root.
if [ "$what" = test ]; then
  src_cache=${XDG_CACHE_HOME:-$HOME/.cache}/softgl/sources
  for f in tests/*/PIP_SOURCES; do
    [ -f "$f" ] || continue
    while read -r spec _; do
      spec=${spec%%#*}
      [ -n "$spec" ] || continue
      dir="$src_cache/${spec%%==*}-${spec##*==}"
      [ -d "$dir" ] && continue
      mkdir -p "$src_cache"
      tmp=$(mktemp -d)
      if python3 -m pip download -q --no-deps --no-binary :all: -d "$tmp" "$spec"; then
        tar xzf "$tmp"/*.tar.gz -C "$src_cache" || echo "setup-deps: could not unpack $spec" >&2
      else
        echo "setup-deps: could not download $spec (tests that run it will skip)" >&2
      fi
      rm -rf "$tmp"
    done < "$f"
  done
fi

if [ ${#missing[@]} -eq 0 ] && [ ${#pip_missing[@]} -eq 0 ]; then exit 0; fi
if [ "$(id -u)" -ne 0 ]; then
  echo "softgl needs these; run as root (or with sudo):" >&2
  [ ${#missing[@]} -gt 0 ] && echo "  apt-get install -y ${missing[*]}" >&2
  [ ${#pip_missing[@]} -gt 0 ] && echo "  python3 -m pip install ${pip_missing[*]}" >&2
  exit 1
fi
if [ ${#missing[@]} -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq || true
  apt-get install -y -qq "${missing[@]}"
fi
if [ ${#pip_missing[@]} -gt 0 ]; then
  # Debian's own python3 is "externally managed" (PEP 668): pip refuses
  # without --break-system-packages there (and needs it only there). If a
  # newer version of a package apt installed is needed (python3-numpy comes
  # with python3-opengl), pip cannot uninstall apt's copy; --ignore-installed
  # puts its own beside it, under /usr/local, which is found first.
  python3 -m pip install -q "${pip_missing[@]}" ||
    python3 -m pip install -q --break-system-packages "${pip_missing[@]}" ||
    python3 -m pip install -q --break-system-packages --ignore-installed "${pip_missing[@]}"
fi
