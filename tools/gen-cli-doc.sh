#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Writes docs/cli.md from loamap-pack's option table (loamap-pack --help-markdown).
#   BUILD_DIR=...   the build folder with loamap-pack (default: build)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
"${BUILD_DIR:-build}"/preprocessor/loamap-pack --help-markdown >docs/cli.md.tmp
mv docs/cli.md.tmp docs/cli.md
echo "tools/gen-cli-doc.sh: wrote docs/cli.md"
