#!/usr/bin/env bash
# srs setup: installs the Debian 12 packages srs needs (only those missing),
# configures and builds in Release, then optionally starts the studio or runs
# every test headless. Idempotent: run it as often as you like.
#
#   scripts/setup.sh          set up and build
#   scripts/setup.sh run      ... then start srs-studio on the built-in demo
#   scripts/setup.sh test     ... then run the whole test suite headless (ctest): the
#                             release tree, then the sanitizer tree (clang, ASan + UBSan,
#                             the fuzz targets' short runs; build/sanitize)
#   scripts/setup.sh test-release | test-sanitize   only one of the two
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
action="${1:-build}"
case "$action" in build|run|test|test-release|test-sanitize) ;; *)
    echo "usage: scripts/setup.sh [build|run|test|test-release|test-sanitize]" >&2; exit 2;;
esac

# The packages of docs/platform.md (from shared/spec/PLATFORM.md) plus the
# header-only libraries srs uses (nlohmann-json, CLI11).
packages=(
  build-essential cmake ninja-build pkg-config
  qt6-base-dev qt6-base-dev-tools qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools
  libqt6opengl6-dev qt6-charts-dev libqt6sql6-sqlite libgl1-mesa-dev
  libopencv-dev libopencv-contrib-dev libeigen3-dev libvtk9-dev libsqlite3-dev
  libglew-dev libegl-dev libgl1-mesa-dri fonts-dejavu-core xvfb xauth opencv-doc
  libgtest-dev libgmock-dev libbenchmark-dev nlohmann-json3-dev libcli11-dev
  libjpeg62-turbo-dev clang libclang-rt-14-dev clang-tidy
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]})); then
  echo "setup: installing ${#missing[@]} missing Debian packages: ${missing[*]}"
  sudo_cmd=()
  if [[ $(id -u) -ne 0 ]]; then
    if command -v sudo >/dev/null; then sudo_cmd=(sudo); else
      echo "setup: error: not root and no sudo; install as root: apt-get install ${missing[*]}" >&2
      exit 1
    fi
  fi
  export DEBIAN_FRONTEND=noninteractive
  if ! "${sudo_cmd[@]}" apt-get update -qq; then
    echo "setup: error: 'apt-get update' failed (network or apt sources?)" >&2; exit 1
  fi
  if ! "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/tmp/srs-apt.log 2>&1; then
    tail -20 /tmp/srs-apt.log >&2
    echo "setup: error: apt-get install failed for: ${missing[*]} (log: /tmp/srs-apt.log)" >&2
    exit 1
  fi
  echo "setup: packages installed"
else
  echo "setup: all ${#packages[@]} Debian packages present"
fi

jobs="$(nproc 2>/dev/null || echo 2)"
echo "setup: configuring (Release, build/release)"
cmake --preset release >/tmp/srs-configure.log 2>&1 || { cat /tmp/srs-configure.log >&2;
  echo "setup: error: cmake configure failed" >&2; exit 1; }
echo "setup: building with $jobs jobs"
cmake --build --preset release -j "$jobs"

case "$action" in
  build) echo "setup: done; binaries in build/release/app" ;;
  run)
    if [[ -z "${DISPLAY:-}" && -z "${WAYLAND_DISPLAY:-}" && -z "${QT_QPA_PLATFORM:-}" ]]; then
      echo "setup: no display found; starting srs-studio under xvfb-run (invisible)." >&2
      echo "setup: on a desktop, run build/release/app/studio/srs-studio directly." >&2
      exec xvfb-run -a build/release/app/studio/srs-studio --demo c1
    fi
    exec build/release/app/studio/srs-studio --demo c1 ;;
  test|test-release|test-sanitize)
    export QT_QPA_PLATFORM=offscreen
    XDG_RUNTIME_DIR="$(mktemp -d)"; export XDG_RUNTIME_DIR
    status=0
    if [[ $action != test-sanitize ]]; then
      echo "setup: ctest, release tree (build/release)"
      ctest --preset release -j "$jobs" || status=$?
    fi
    if [[ $action != test-release ]]; then
      echo "setup: configuring and building the sanitizer tree (clang, ASan + UBSan, build/sanitize)"
      cmake --preset sanitize >/tmp/srs-configure-sanitize.log 2>&1 || {
        cat /tmp/srs-configure-sanitize.log >&2; echo "setup: error: sanitize configure failed" >&2; exit 1; }
      cmake --build --preset sanitize -j "$jobs"
      echo "setup: ctest, sanitizer tree (core, CLI, bad-input corpus, fuzz targets)"
      ctest --preset sanitize -j "$jobs" || status=$?
    fi
    exit "$status" ;;
esac
