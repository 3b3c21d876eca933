#!/usr/bin/env bash
# Builds and tests hfvc as a colcon package (package.xml, build_type cmake) in a throw-away
# workspace whose src/hfvc is a symlink to this repository, then prints colcon's test results.
#
#   scripts/colcon_check.sh [CMAKE_ARG ...]     e.g. scripts/colcon_check.sh -DHFVC_BUILD_SIM=OFF
#
# Extra arguments go to CMake (colcon build --cmake-args). Exit status: 0 when the build and every
# test pass. HFVC_COLCON_KEEP=1 keeps the workspace (its path is printed) for a look at the logs;
# otherwise it is removed, also on failure.
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
ws="$(mktemp -d "${TMPDIR:-/tmp}/hfvc-colcon.XXXXXX")"
if [[ "${HFVC_COLCON_KEEP:-0}" == 1 ]]; then
  echo "colcon_check: workspace kept in ${ws}"
else
  trap 'rm -rf "${ws}"' EXIT
fi
mkdir -p "${ws}/src"
ln -s "${repo}" "${ws}/src/hfvc"

# colcon and its plug-ins are Debian's (/usr/bin/python3); a pyenv python3 earlier on PATH lacks
# their modules, so Debian's tools come first.
export PATH="/usr/bin:${PATH}"
export CMAKE_BUILD_PARALLEL_LEVEL="${CMAKE_BUILD_PARALLEL_LEVEL:-2}"
# Without a -j in MAKEFLAGS colcon runs ninja with -l<cores> too, which on a shared, loaded
# machine (load above the core count) holds the build to one job at a time.
export MAKEFLAGS="${MAKEFLAGS:--j${CMAKE_BUILD_PARALLEL_LEVEL}}"
cd "${ws}"

start=${SECONDS}
colcon build --paths src/hfvc --build-base build --install-base install \
  --event-handlers console_direct+ \
  --cmake-args -G Ninja -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=/usr/bin/python3 "$@"
built=${SECONDS}
# --return-code-on-test-failure: colcon test would exit 0 when tests fail.
colcon test --paths src/hfvc --build-base build --install-base install \
  --event-handlers console_direct+ --return-code-on-test-failure \
  --ctest-args --output-on-failure -j2
colcon test-result --test-result-base build --verbose
echo "colcon_check: build $((built - start)) s, test $((SECONDS - built)) s"
