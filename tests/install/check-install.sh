#!/usr/bin/env bash
# Installs the build tree into a temporary prefix, then builds and runs a consumer that finds it with
# find_package(qorient), and a second that pulls the source tree in with add_subdirectory.
# Usage: check-install.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
test -f "$tmp/prefix/lib/cmake/qorient/qorientConfig.cmake"
test -f "$tmp/prefix/lib/cmake/qorient/qorientConfigVersion.cmake"
test -f "$tmp/prefix/include/qorient/qorient.hpp" || test -f "$tmp/prefix/include/qorient/math.hpp"
cmake -S "$src/tests/install/consumer" -B "$tmp/find" -DCMAKE_PREFIX_PATH="$tmp/prefix" >/dev/null
cmake --build "$tmp/find" >/dev/null
"$tmp/find/consumer"
echo "find_package(qorient): ok"
cmake -S "$src/tests/install/consumer" -B "$tmp/sub" -DQORIENT_CONSUMER_SUBDIR="$src" >/dev/null
cmake --build "$tmp/sub" >/dev/null
"$tmp/sub/consumer"
test ! -e "$tmp/sub/qorient/tests" || { echo "tests were configured in a subproject build"; exit 1; }
echo "add_subdirectory(qorient): ok"
