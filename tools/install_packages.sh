#!/bin/sh
# install_packages.sh [--print | --missing] [GROUP...]: the Debian and Ubuntu packages shadelab
# needs, listed once. With no option it installs the ones that are missing (apt-get, as root or
# through sudo) and does nothing, not even `apt-get update`, when none is.
#   build    compilers, CMake, GL, GLFW and the libraries, and the test suite's models
#            (assimp-testmodels: OBJ files no one here wrote; always included)
#   book     pandoc, and Node.js with KaTeX to typeset the book's maths
#   browser  Chromium, for the book's browser test (big; Ubuntu ships it as a snap)
#   clang    Debian's clang, for the portability build (the `clang` CMake preset)
#   images   podman, mmdebstrap and runc, to build the container images (tools/images/)
#   all      every group but images
# Used by ./shadelab on first use, by .ci/run, and by the devcontainer's Dockerfile, so the
# three cannot drift apart.
set -eu

BUILD_PACKAGES="cmake ninja-build g++ lld pkg-config python3 python3-glad libglfw3-dev libglm-dev
  libosmesa6-dev libegl-dev libegl-mesa0 libgl1-mesa-dri libtinyobjloader-dev doctest-dev
  libstb-dev libimgui-dev nlohmann-json3-dev libcli11-dev xvfb xauth bubblewrap
  python3-jsonschema"
# For the tests, not the build: the OBJ files (with .mtl files and textures) that
# tests/obj_corpus_check.py renders in chapters 02, 11 and 12, and Xlib's headers for
# tests/xdnd_drop.c, which drops a file onto a window (window/drop; only a recommendation of
# libglfw3-dev, so named here: without it the test would not be declared).
TEST_PACKAGES="assimp-testmodels libx11-dev"
BOOK_PACKAGES="pandoc nodejs libjs-katex"
BROWSER_PACKAGES="chromium"
CLANG_PACKAGES="clang"
IMAGES_PACKAGES="podman mmdebstrap runc"

say() { printf 'install_packages: %s\n' "$*"; }
die() { printf 'install_packages: %s\n' "$1" >&2; exit "${2:-1}"; }

mode=install
case "${1:-}" in
  --print) mode=print; shift ;;
  --missing) mode=missing; shift ;;
  -h | --help) sed -n '2,14s/^# \{0,1\}//p' "$0"; exit 0 ;;
esac

packages="$BUILD_PACKAGES $TEST_PACKAGES"
for group in "$@"; do
  case "$group" in
    build) ;;
    book) packages="$packages $BOOK_PACKAGES" ;;
    browser) packages="$packages $BROWSER_PACKAGES" ;;
    clang) packages="$packages $CLANG_PACKAGES" ;;
    images) packages="$packages $IMAGES_PACKAGES" ;;
    all) packages="$packages $BOOK_PACKAGES $BROWSER_PACKAGES $CLANG_PACKAGES" ;;
    *) die "unknown group '$group' (build, book, browser, clang, images or all)" 2 ;;
  esac
done
# One line, one space between names (word splitting is the point here).
# shellcheck disable=SC2086,SC2116
packages=$(echo $packages)
if [ "$mode" = print ]; then
  echo "$packages"
  exit 0
fi

command -v dpkg-query >/dev/null 2>&1 ||
  die "this is not a Debian or Ubuntu system; install the equivalents of: $packages
(or open the repository in its devcontainer, .devcontainer/)"
missing=""
for package in $packages; do
  status=$(dpkg-query -W -f='${Status}' "$package" 2>/dev/null || true)
  [ "$status" = "install ok installed" ] || missing="$missing $package"
done
missing=${missing# }
if [ "$mode" = missing ]; then
  [ -z "$missing" ] || echo "$missing"
  exit 0
fi
[ -n "$missing" ] || exit 0

install="apt-get install -y $missing"
if [ "$(id -u)" -eq 0 ]; then
  runner=""
elif command -v sudo >/dev/null 2>&1; then
  runner="sudo "
else
  die "missing packages; as root, run: apt-get update && $install"
fi
say "missing packages; running: ${runner}apt-get update && ${runner}$install"
# $runner is empty or "sudo ": unquoted on purpose.
# shellcheck disable=SC2086
${runner}apt-get update -q || die "apt-get update failed"
# shellcheck disable=SC2086
${runner}env DEBIAN_FRONTEND=noninteractive $install || die "apt-get install failed"
