#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Writes the generated pages: docs/cli.md from loamap-pack's option table (loamap-pack
# --help-markdown) and docs/style.md from the options' key table (loamap-render --style-doc).
#   BUILD_DIR=...   the build folder with loamap-pack and loamap-render (default: build)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
"${BUILD_DIR:-build}"/preprocessor/loamap-pack --help-markdown >docs/cli.md.tmp
mv docs/cli.md.tmp docs/cli.md
"${BUILD_DIR:-build}"/tools/loamap-render --style-doc >docs/style.md.tmp
mv docs/style.md.tmp docs/style.md
echo "tools/gen-cli-doc.sh: wrote docs/cli.md and docs/style.md"
