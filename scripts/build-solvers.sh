#!/usr/bin/env bash
# Build everything under solvers/ with wmake against Debian's OpenFOAM libraries in /usr/lib.
# Skips the build when no file under solvers/ changed since the last successful build, nor the
# parameter registry the solvers' generated header comes from.
# SPDX-License-Identifier: GPL-3.0-or-later
set -euo pipefail

# With --check it only says whether the build is current (exit 0) or not (exit 1).
repo=$(cd "$(dirname "$0")/.." && pwd)
check=false
if [ "${1:-}" = "--check" ]; then
  check=true
  shift
fi
build=${1:-$repo/build}
mkdir -p "$build"
build=$(cd "$build" && pwd)  # Allwmake changes directory: every path must be absolute
src="$build/openfoam-src"
out="$build/platforms"
stamp="$out/.solvers-hash"

hash=$( (cd "$repo" && find solvers -type f ! -path '*/lnInclude/*' ! -path '*/Make/linux64*' \
          -print0 | sort -z | xargs -0 sha1sum; \
          sha1sum harness/case/parameters.py harness/case/codegen.py harness/case/methods.py; \
          cat "$src/.harness-prepared") | sha1sum | cut -d' ' -f1)
if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$hash" ] \
   && [ -x "$out/bin/fracturePICFoam" ] && [ -f "$out/lib/libproppantParcels.so" ]; then
  exit 0
fi
if $check; then
  exit 1
fi

echo "setup: building solvers (log: $build/solvers-build.log)"
mkdir -p "$out/bin" "$out/lib"
set +u
# shellcheck disable=SC1091
source "$src/etc/bashrc" > /dev/null 2>&1 || true
set -u
export FOAM_LIBBIN=/usr/lib
export FOAM_USER_APPBIN="$out/bin"
export FOAM_USER_LIBBIN="$out/lib"
export WM_NCOMPPROCS=${WM_NCOMPPROCS:-$(nproc)}
if ! "$repo/solvers/Allwmake" > "$build/solvers-build.log" 2>&1; then
  grep -E -B2 -A6 "error|Error" "$build/solvers-build.log" | head -60 >&2
  echo "setup: solver build failed; full log in $build/solvers-build.log" >&2
  exit 1
fi
echo "$hash" > "$stamp"
