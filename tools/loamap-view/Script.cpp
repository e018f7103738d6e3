// SPDX-License-Identifier: MIT
#include "Script.h"

#include <loamap/FileIo.h>

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

namespace loamap::view {

namespace {

using Op = ScriptCommand::Op;

struct Grammar {
    std::string_view name;
    Op op;
    int minNumbers, maxNumbers; // numeric arguments
    bool word;                  // one word argument instead of numbers
};

constexpr std::array<Grammar, 12> kGrammar{{
    {"size", Op::Size, 2, 2, false},
    {"drag", Op::Drag, 4, 5, false},
    {"wheel", Op::Wheel, 3, 3, false},
    {"pinch", Op::Pinch, 3, 3, false},
    {"rotate", Op::Rotate, 3, 3, false},
    {"tilt", Op::Tilt, 3, 3, false},
    {"key", Op::Key, 0, 0, true},
    {"click", Op::Click, 2, 2, false},
    {"wait", Op::Wait, 1, 1, false},
    {"shot", Op::Shot, 0, 0, true},
    {"location", Op::Location, 2, 4, false},
    {"follow", Op::Follow, 0, 0, true},
}};

std::optional<double> number(const std::string &s) {
    double v = 0.0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
    return v;
}

// The per-command range checks: sizes and steps positive, a pinch factor > 0, a wait >= 0, a
// shot name that is a plain file name.
std::string problem(const ScriptCommand &c) {
    const auto &n = c.numbers;
    switch (c.op) {
    case Op::Size:
        return n[0] >= 16 && n[1] >= 16 && n[0] <= 8192 && n[1] <= 8192 ? "" : "size: 16..8192";
    case Op::Drag:
        return n.size() < 5 || (n[4] >= 1 && n[4] <= 10000) ? "" : "drag: STEPS 1..10000";
    case Op::Pinch:
        return n[2] > 0.0 ? "" : "pinch: FACTOR must be > 0";
    case Op::Wait:
        return n[0] >= 0.0 && n[0] <= 3.6e6 ? "" : "wait: MS 0..3600000";
    case Op::Location:
        return std::abs(n[0]) <= 90.0 && std::abs(n[1]) <= 180.0 && (n.size() < 4 || n[3] >= 0.0)
                   ? ""
                   : "location: LAT -90..90, LON -180..180, ACCURACY >= 0";
    case Op::Follow:
        return c.word == "off" || c.word == "north-up" || c.word == "course-up"
                   ? ""
                   : "follow: off, north-up or course-up";
    case Op::Shot:
        return c.word.find_first_of("/\\") == std::string::npos && c.word != "." && c.word != ".."
                   ? ""
                   : "shot: NAME must be a plain file name";
    default:
        return "";
    }
}

} // namespace

Result<std::vector<ScriptCommand>> parseScript(std::string_view text, const std::string &file) {
    std::vector<ScriptCommand> out;
    std::istringstream in{std::string(text)};
    std::string line;
    for (int lineNo = 1; std::getline(in, line); ++lineNo) {
        if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
        std::istringstream words(line);
        std::vector<std::string> w;
        for (std::string s; words >> s;)
            w.push_back(s);
        if (w.empty()) continue;
        const std::string where = file + ":" + std::to_string(lineNo);
        const Grammar *g = nullptr;
        for (const Grammar &candidate : kGrammar)
            if (candidate.name == w[0]) g = &candidate;
        if (!g) return fail(ErrorCode::InvalidArgument, "unknown command '" + w[0] + "'", where);
        ScriptCommand c;
        c.op = g->op;
        c.line = lineNo;
        const int args = int(w.size()) - 1;
        if (g->word) {
            if (args != 1)
                return fail(ErrorCode::InvalidArgument, std::string(g->name) + ": takes one name",
                            where);
            c.word = w[1];
        } else {
            if (args < g->minNumbers || args > g->maxNumbers)
                return fail(ErrorCode::InvalidArgument,
                            std::string(g->name) + ": takes " + std::to_string(g->minNumbers) +
                                (g->maxNumbers > g->minNumbers
                                     ? " to " + std::to_string(g->maxNumbers)
                                     : std::string()) +
                                " numbers, got " + std::to_string(args),
                            where);
            for (int i = 1; i <= args; ++i) {
                const auto v = number(w[i]);
                if (!v)
                    return fail(ErrorCode::InvalidArgument,
                                std::string(g->name) + ": '" + w[i] + "' is not a number", where);
                c.numbers.push_back(*v);
            }
        }
        if (const std::string why = problem(c); !why.empty())
            return fail(ErrorCode::InvalidArgument, why, where);
        out.push_back(std::move(c));
    }
    return out;
}

Result<std::vector<ScriptCommand>> loadScript(const std::string &path) {
    auto text = readTextFile(path, "the script");
    if (!text) return tl::unexpected(text.error());
    return parseScript(*text, path);
}

} // namespace loamap::view
