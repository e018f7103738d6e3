// SPDX-License-Identifier: MIT
// Runs a parsed script on a Viewer with a headless context: a simulated 60 Hz
// clock, so sessions are deterministic whatever the machine's speed. Shared by
// `loamap-view --headless` and the tests.
#pragma once

#include "Script.h"
#include "Viewer.h"

#include <loamap/platform/EglContext.h>

#include <string>
#include <vector>

namespace loamap::view {

inline constexpr double kScriptFrameS = 1.0 / 60.0;

/** One simulated frame: advances the viewer's clock by kScriptFrameS and draws into the
 *  context's target only when the map needs a frame (frame times include the GPU's work). */
void scriptFrame(Viewer &viewer, platform::EglContext &context);

/** Writes DIR/NAME.png (the complete frame, HUD included), NAME-ids.png and NAME.json. */
Result<void> writeShot(Viewer &viewer, platform::EglContext &context, const std::string &dir,
                       const std::string &name);

/** Runs `script` (from `file`, for errors); shots go to `dumpDir` (created; "" refuses
 *  shots). Every input command is followed by one frame; `drag` by one per step; `wait MS`
 *  is MS of frames. */
struct WaitStat {
    int line = 0;
    double ms = 0.0;
    std::uint64_t frames = 0; ///< frames drawn during the wait (0: the map was idle)
};

Result<void> runScript(Viewer &viewer, platform::EglContext &context,
                       const std::vector<ScriptCommand> &script, const std::string &file,
                       const std::string &dumpDir, std::vector<WaitStat> *waits = nullptr);

struct FrameTimes {
    double medianMs = 0.0;
    double p95Ms = 0.0;
};
FrameTimes frameTimes(const Viewer &viewer);

/** `text` to `path` through a temp file and a rename. */
Result<void> writeText(const std::string &path, const std::string &text);

} // namespace loamap::view
