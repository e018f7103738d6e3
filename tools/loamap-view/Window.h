// SPDX-License-Identifier: MIT
// loamap-view's window loop (SDL2): real input, or a script turned into SDL events, so the
// event translation itself is tested (SDL's offscreen driver in CI).
#pragma once

#include "Script.h"
#include "Viewer.h"

#include <loamap/platform/SdlWindow.h>

#include <string>
#include <vector>

namespace loamap::view {

/** Runs until Esc or the window closes. With `script`, its commands become SDL events (drags
 *  as button and motion events, wheels, multigestures, keys) on a simulated 60 Hz clock, shots
 *  read the window's framebuffer into `dumpDir`, and the loop ends after the last command. */
Result<int> runWindow(Viewer &viewer, platform::SdlWindow &window,
                      const std::vector<ScriptCommand> *script = nullptr,
                      const std::string &scriptFile = {}, const std::string &dumpDir = {});

} // namespace loamap::view
