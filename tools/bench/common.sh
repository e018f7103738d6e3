# SPDX-License-Identifier: MIT
# Sourced by the tools/bench-*.sh scripts: the repository root as the working directory ($root),
# the build folder ($build: BUILD_DIR, default build) and a scratch folder removed on exit ($tmp).
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
cd "$root"
build="$(realpath -m "${BUILD_DIR:-build}")"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
