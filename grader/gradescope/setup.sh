#!/usr/bin/env bash
# Gradescope: upload this folder's setup.sh and run_autograder with the repository (zip the whole
# repository, or clone it here). Gradescope runs setup.sh once, as root, on Ubuntu: it installs
# the Debian packages, builds the solutions and the grader, and bakes the solutions' images of
# every view into the image (grader/reference_cache.hpp), so that no student's run renders them.
# It reads AUTOGRADER_ROOT, SHADELAB_SOURCE, SHADELAB_GRADER, SHADELAB_CHAPTERS, SHADELAB_VIEWS and
# SHADELAB_REFERENCE_CACHE as run_autograder does (see there), with the same defaults.
set -euo pipefail
ROOT=${AUTOGRADER_ROOT:-/autograder}
SOURCE=${SHADELAB_SOURCE:-$ROOT/source}
GRADER=${SHADELAB_GRADER:-$SOURCE/build/bin/shadelab_grade}
VIEWS=${SHADELAB_VIEWS:-$SOURCE/hidden_views}
# Beside the build, which is made here and read-only to every student process (no sandbox
# mounts it); run_autograder names the same folder.
export SHADELAB_REFERENCE_CACHE=${SHADELAB_REFERENCE_CACHE:-$SOURCE/build/reference-cache}
cd "$SOURCE"
./shadelab build
args=()
[ -d "$VIEWS" ] && args+=(--views "$VIEWS")
# shellcheck disable=SC2086
"$GRADER" ${SHADELAB_CHAPTERS:-} --bake-references "${args[@]}"
