// SPDX-License-Identifier: MIT
#include "ViewArgs.h"

#include <algorithm>
#include <limits>

namespace loamap::tools {

std::set<std::string> withViewOptions(std::set<std::string> v) {
    v.insert({"width", "height", "look-at", "distance", "pitch", "heading", "transition", "loa", "landmarks",
              "d-start", "max-landmarks", "breathing", "clip-blocks", "view", "bend-angle",
              "bend-radius", "focus-distance", "terrain", "levels", "step-m", "gamma", "terrain-style",
              "gamma-mode", "lens", "index-every", "terrain-error"});
    return v;
}

std::set<std::string> withViewFlags(std::set<std::string> f) {
    f.insert({"snap", "colour-by-height"});
    return f;
}

Result<View> parseView(const Args& args, const pack::Manifest* m) {
    View v;
    auto width = args.integer("width", 1024);
    auto height = args.integer("height", 768);
    if (!width) return tl::unexpected(width.error());
    if (!height) return tl::unexpected(height.error());
    if (*width < 1 || *height < 1 || *width > 16384 || *height > 16384)
        return fail(ErrorCode::InvalidArgument, "--width/--height must be 1..16384");
    v.width = *width;
    v.height = *height;
    glm::dvec3 target(0.0);
    double frameDistance = 150.0;
    if (m) {
        const auto& b = m->origin.boundsM;
        target = glm::dvec3(0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3]), 0.0);
        frameDistance = 1.1 * std::max(b[2] - b[0], b[3] - b[1]);
    }
    if (args.has("look-at")) {
        auto xy = args.numbers("look-at", 2);
        if (!xy) return tl::unexpected(xy.error());
        target = glm::dvec3((*xy)[0], (*xy)[1], 0.0);
    }
    auto distance = args.number("distance", frameDistance);
    auto pitch = args.number("pitch", m ? 50.0 : 35.0);
    auto heading = args.number("heading", m ? 0.0 : 30.0);
    for (const auto* r : {&distance, &pitch, &heading})
        if (!*r) return tl::unexpected(r->error());
    if (*distance <= 0) return fail(ErrorCode::InvalidArgument, "--distance must be positive");
    if (*pitch < 0 || *pitch > 90) return fail(ErrorCode::InvalidArgument, "--pitch must be 0..90");
    v.camera = Camera::lookAt(target, *distance, *pitch, *heading);
    if (auto t = args.get("transition")) {
        if (*t == "alpha") v.options.transition = TransitionMode::Alpha;
        else if (*t == "vertical") v.options.transition = TransitionMode::Vertical;
        else return fail(ErrorCode::InvalidArgument, "--transition must be alpha or vertical");
    }
    v.options.snap = args.has("snap");
    v.options.colourByHeight = args.has("colour-by-height");
    if (auto lm = args.get("landmarks")) {
        if (*lm != "on" && *lm != "off") return fail(ErrorCode::InvalidArgument, "--landmarks must be on or off");
        v.options.landmarks = *lm == "on";
    }
    if (args.has("d-start")) {
        auto ds = args.number("d-start", 0.0);
        if (!ds) return tl::unexpected(ds.error());
        if (*ds <= 0) return fail(ErrorCode::InvalidArgument, "--d-start must be positive");
        v.options.dStartOverrideM = float(*ds);
    }
    if (auto cb = args.get("clip-blocks")) {
        if (*cb != "on" && *cb != "off") return fail(ErrorCode::InvalidArgument, "--clip-blocks must be on or off");
        v.options.clipBlocks = *cb == "on";
    }
    if (auto view = args.get("view")) {
        if (*view == "perspective") v.options.view = ViewMode::Perspective;
        else if (*view == "birdseye") v.options.view = ViewMode::BirdsEye;
        else if (*view == "pedestrian") v.options.view = ViewMode::Pedestrian;
        else return fail(ErrorCode::InvalidArgument, "--view must be perspective, birdseye or pedestrian");
    }
    for (auto [name, field] : {std::pair{"bend-angle", &v.options.bendAngleDeg}, {"bend-radius", &v.options.bendRadiusM},
                               {"focus-distance", &v.options.focusDistanceM}}) {
        if (!args.has(name)) continue;
        auto x = args.number(name, 0.0);
        if (!x) return tl::unexpected(x.error());
        *field = *x;
    }
    if (auto t = args.get("terrain")) {
        if (*t != "smooth" && *t != "stepped") return fail(ErrorCode::InvalidArgument, "--terrain must be smooth or stepped");
        v.options.terrain = *t == "stepped" ? TerrainMode::Stepped : TerrainMode::Smooth;
    }
    if (auto t = args.get("terrain-style")) {
        if (*t == "shaded") v.options.terrainStyle = TerrainStyle::Shaded;
        else if (*t == "hypsometric") v.options.terrainStyle = TerrainStyle::Hypsometric;
        else if (*t == "tinted") v.options.terrainStyle = TerrainStyle::Tinted;
        else if (*t == "tanaka") v.options.terrainStyle = TerrainStyle::Tanaka;
        else return fail(ErrorCode::InvalidArgument, "--terrain-style must be shaded, hypsometric, tinted or tanaka");
    }
    if (auto t = args.get("gamma-mode")) {
        if (*t == "global") v.options.gammaMode = GammaMode::Global;
        else if (*t == "distance") v.options.gammaMode = GammaMode::Distance;
        else if (*t == "lens") v.options.gammaMode = GammaMode::Lens;
        else return fail(ErrorCode::InvalidArgument, "--gamma-mode must be global, distance or lens");
    }
    auto levels = args.integer("levels", v.options.terrainLevels);
    if (!levels || *levels < 1 || *levels > 10000) return fail(ErrorCode::InvalidArgument, "--levels must be 1..10000");
    v.options.terrainLevels = *levels;
    auto every = args.integer("index-every", v.options.indexEvery);
    if (!every || *every < 0) return fail(ErrorCode::InvalidArgument, "--index-every must be >= 0");
    v.options.indexEvery = *every;
    if (args.has("step-m")) {
        auto st = args.number("step-m", 0.0);
        if (!st || *st <= 0.01) return fail(ErrorCode::InvalidArgument, "--step-m must be > 0.01");
        v.options.terrainStepM = *st;
    }
    auto terrErr = args.number("terrain-error", v.options.terrainPixelError);
    if (!terrErr || *terrErr <= 0.1) return fail(ErrorCode::InvalidArgument, "--terrain-error must be > 0.1 px");
    v.options.terrainPixelError = *terrErr;
    auto gamma = args.number("gamma", v.options.gamma);
    if (!gamma || *gamma < 0 || *gamma > 1) return fail(ErrorCode::InvalidArgument, "--gamma must be 0..1");
    v.options.gamma = *gamma;
    if (args.has("lens")) {
        auto l = args.numbers("lens", 3);
        if (!l) return tl::unexpected(l.error());
        v.options.lensCentreEnu = glm::dvec2((*l)[0], (*l)[1]);
        v.options.lensRadiusM = (*l)[2];
        v.options.gammaMode = GammaMode::Lens;
    }
    auto maxLm = args.integer("max-landmarks", v.options.maxLandmarks);
    if (!maxLm || *maxLm < 0 || *maxLm > 64) return fail(ErrorCode::InvalidArgument, "--max-landmarks must be 0..64");
    v.options.maxLandmarks = *maxLm;
    auto breathing = args.number("breathing", 0.0);
    if (!breathing || *breathing < 0 || *breathing >= 1) return fail(ErrorCode::InvalidArgument, "--breathing must be 0..1");
    v.options.breathing = float(*breathing);
    if (args.has("loa")) {
        auto loa = args.integer("loa", 0);
        if (!loa) return tl::unexpected(loa.error());
        if (!m || *loa < 0 || std::size_t(*loa) >= m->loas.size())
            return fail(ErrorCode::InvalidArgument, "--loa out of range for this pack");
        // One LOA at every distance: its range covers everything, the others nothing.
        const float inf = std::numeric_limits<float>::max();
        v.options.loaRangeOverrides.assign(m->loas.size(), {inf, inf, inf, inf});
        v.options.loaRangeOverrides[std::size_t(*loa)] = {0.0f, 0.0f, inf, inf};
    }
    return v;
}

} // namespace loamap::tools
