// SPDX-License-Identifier: MIT
// The view options shared by loamap-render and loamap-bench.
#pragma once

#include <loamap/Args.h>
#include <loamap/Camera.h>
#include <loamap/MapRenderer.h>
#include <loamap/pack/Manifest.h>

namespace loamap::tools {

struct View {
    int width = 1024;
    int height = 768;
    Camera camera;
    MapOptions options;
};

/** Adds --width --height --look-at --distance --pitch --heading --transition --loa
 *  --landmarks on|off --d-start M --max-landmarks N --breathing B. */
std::set<std::string> withViewOptions(std::set<std::string> valued);
/** Adds --snap. */
std::set<std::string> withViewFlags(std::set<std::string> flags);

/** Applies the style --style names: a built-in one ("day", "night") or a style document file
 *  (docs/style.md). */
Result<void> applyStyleFile(const std::string &nameOrPath, MapOptions &options);

/** Reads the view options (--style first, the others over it); `manifest` (may be null) gives the
 * default framing and LOA count. */
Result<View> parseView(const Args &args, const pack::Manifest *manifest);

} // namespace loamap::tools
