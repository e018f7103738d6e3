// SPDX-License-Identifier: MIT
#include "ScriptRunner.h"

#include "common/Png.h"

#include <loamap/FileIo.h>
#include <loamap/testing/RendererInspector.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

using loamap::testing::inspect;

namespace loamap::view {

namespace {

double percentile(std::vector<double> v, double p) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, std::size_t(p * double(v.size() - 1) + 0.5))];
}

} // namespace

Result<void> writeText(const std::string &path, const std::string &text) {
    return writeFileAtomically(
        path, std::span(reinterpret_cast<const std::uint8_t *>(text.data()), text.size()));
}

FrameTimes frameTimes(const Viewer &v) {
    return {percentile(v.frameMs(), 0.5), percentile(v.frameMs(), 0.95)};
}

void scriptFrame(Viewer &v, platform::EglContext &ctx) {
    if (!v.advance(kScriptFrameS)) return;
    ctx.bindTarget();
    v.render(true);
}

Result<void> writeShot(Viewer &v, platform::EglContext &ctx, const std::string &dir,
                       const std::string &name) {
    const int w = v.width(), h = v.height();
    ctx.bindTarget();
    inspect(v.map()).renderComplete(w, h);
    v.drawHud();
    const tools::Image colour{w, h, ctx.readRgba()};
    const tools::Image ids{w, h, inspect(v.map()).renderIds(w, h)};
    const std::string base = (std::filesystem::path(dir) / name).string();
    if (auto ok = tools::writePng(base + ".png", colour); !ok) return ok;
    if (auto ok = tools::writePng(base + "-ids.png", ids); !ok) return ok;
    return writeText(base + ".json", v.stateJson() + "\n");
}

Result<void> runScript(Viewer &v, platform::EglContext &ctx,
                       const std::vector<ScriptCommand> &script, const std::string &file,
                       const std::string &dump, std::vector<WaitStat> *waits) {
    if (!dump.empty()) {
        std::error_code ec;
        std::filesystem::create_directories(dump, ec);
        if (ec) return fail(ErrorCode::Io, "cannot create the dump folder: " + ec.message(), dump);
    }
    using Op = ScriptCommand::Op;
    scriptFrame(v, ctx);
    for (const ScriptCommand &c : script) {
        const auto &n = c.numbers;
        const std::string where = file + ":" + std::to_string(c.line);
        switch (c.op) {
        case Op::Size:
            if (auto ok = ctx.resizeTarget(int(n[0]), int(n[1])); !ok) return ok;
            v.resize(int(n[0]), int(n[1]), 1.0);
            break;
        case Op::Drag: {
            const int steps = n.size() > 4 ? int(n[4]) : 10;
            const glm::dvec2 a(n[0], n[1]), b(n[2], n[3]);
            v.pointerDown(a);
            scriptFrame(v, ctx);
            for (int i = 1; i <= steps; ++i) {
                v.pointerMove(glm::mix(a, b, double(i) / steps));
                scriptFrame(v, ctx);
            }
            v.pointerUp(b);
            break;
        }
        case Op::Wheel:
            v.wheel({n[0], n[1]}, n[2]);
            break;
        case Op::Pinch:
            v.pinch({n[0], n[1]}, n[2]);
            break;
        case Op::Rotate:
            v.twist(n[2]);
            break;
        case Op::Tilt:
            v.tilt(n[2]);
            break;
        case Op::Key:
            if (!v.key(c.word))
                return fail(ErrorCode::InvalidArgument, "unknown key '" + c.word + "'", where);
            break;
        case Op::Location:
            if (auto ok = v.setLocation(
                    n[0], n[1], n.size() > 2 ? n[2] : std::numeric_limits<double>::quiet_NaN(),
                    n.size() > 3 ? n[3] : 10.0);
                !ok)
                return fail(ErrorCode::InvalidArgument, ok.error().message, where);
            break;
        case Op::Follow:
            v.setFollow(followModeOf(c.word));
            break;
        case Op::Click:
            v.pointerDown({n[0], n[1]});
            v.pointerUp({n[0], n[1]});
            break;
        case Op::Wait: {
            const std::uint64_t before = v.framesRendered();
            for (long i = 0, frames = std::lround(n[0] / 1000.0 / kScriptFrameS); i < frames; ++i)
                scriptFrame(v, ctx);
            if (waits) waits->push_back({c.line, n[0], v.framesRendered() - before});
            continue; // the wait was the frames
        }
        case Op::Shot:
            if (dump.empty())
                return fail(ErrorCode::InvalidArgument, "shot needs --dump DIR", where);
            if (auto ok = writeShot(v, ctx, dump, c.word); !ok) return ok;
            continue;
        }
        scriptFrame(v, ctx);
        if (v.quitRequested()) break;
    }
    return {};
}

} // namespace loamap::view
