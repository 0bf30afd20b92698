#!/usr/bin/env bash
# Installs the build BUILD_DIR into a temporary prefix, then builds and runs tests/downstream/ against it
# through find_package(sylva): what another project sees of an installed sylva.
set -euo pipefail
build_dir=$1
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
work=$(mktemp -d /tmp/sylva-downstream.XXXXXX)
trap 'rm -rf "$work"' EXIT
cmake --install "$build_dir" --prefix "$work/prefix" > "$work/install.log"
cmake -S "$here" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$work/prefix" > "$work/configure.log" \
  || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/build" > "$work/build.log" || { cat "$work/build.log"; exit 1; }
"$work/build/flat_soil"
# The same source tree added to another project as a subdirectory: configured only (its build is the one above).
cmake -S "$here/subproject" -B "$work/subproject" -G Ninja -DSYLVA_SOURCE_DIR="$here/../.." > "$work/subproject.log" \
  || { cat "$work/subproject.log"; exit 1; }
grep "sylva as a subdirectory" "$work/subproject.log"
