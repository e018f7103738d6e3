// SPDX-License-Identifier: MIT
// loamap-view's scripts: one command a line, '#' starts a comment. Parsed up front,
// so a bad line fails before anything runs, naming the file and the line.
#pragma once

#include <loamap/Result.h>

#include <string>
#include <string_view>
#include <vector>

namespace loamap::view {

struct ScriptCommand {
    enum class Op {
        Size,
        Drag,
        Wheel,
        Pinch,
        Rotate,
        Tilt,
        Key,
        Click,
        Wait,
        Shot,
        Location,
        Follow
    };
    Op op = Op::Wait;
    std::vector<double> numbers; ///< the command's numeric arguments, in order
    std::string word;            ///< key name or shot name
    int line = 0;
};

/** The commands and their arguments:
 *    size W H | drag X0 Y0 X1 Y1 [STEPS] | wheel X Y CLICKS | pinch X Y FACTOR |
 *    rotate X Y DEG | tilt X Y DEG | key NAME | click X Y | wait MS | shot NAME |
 *    location LAT LON [HEADING [ACCURACY]] | follow off|north-up|course-up
 *  `file` names the source in errors ("FILE:LINE: ..."). */
Result<std::vector<ScriptCommand>> parseScript(std::string_view text, const std::string &file);

/** Reads and parses a script file. */
Result<std::vector<ScriptCommand>> loadScript(const std::string &path);

} // namespace loamap::view
