// SPDX-License-Identifier: MIT
#include "ViewArgs.h"

#include <loamap/FileIo.h>
#include <loamap/Geodesy.h>
#include <loamap/Names.h>
#include <loamap/StyleJson.h>

#include <algorithm>
#include <limits>

namespace loamap::tools {

std::set<std::string> withViewOptions(std::set<std::string> v) {
    v.insert({"width",         "height",         "look-at",       "distance",    "pitch",
              "heading",       "transition",     "loa",           "landmarks",   "d-start",
              "max-landmarks", "breathing",      "clip-blocks",   "view",        "bend-angle",
              "bend-radius",   "focus-distance", "terrain",       "levels",      "step-m",
              "gamma",         "terrain-style",  "gamma-mode",    "lens",        "index-every",
              "terrain-error", "drape",          "lod-reference", "lens-cut",    "corridor-m",
              "corridor",      "labels",         "label-size",    "pixel-ratio", "pois",
              "style",         "choremes",       "cages",         "depth-cues",  "center"});
    return v;
}

std::set<std::string> withViewFlags(std::set<std::string> f) {
    f.insert({"snap", "colour-by-height", "no-attribution"});
    return f;
}

namespace {

// --NAME value: one of the enum's names (loamap/Names.h).
template <typename E> Result<void> parseEnum(const Args &args, const char *name, E &out) {
    auto t = args.get(name);
    if (!t) return {};
    auto e = parseName<E>(*t);
    if (!e)
        return fail(ErrorCode::InvalidArgument,
                    std::string("--") + name + " must be " + nameList<E>());
    out = *e;
    return {};
}

Result<void> parseOnOff(const Args &args, const char *name, bool &out) {
    auto t = args.get(name);
    if (!t) return {};
    if (*t != "on" && *t != "off")
        return fail(ErrorCode::InvalidArgument, std::string("--") + name + " must be on or off");
    out = *t == "on";
    return {};
}

} // namespace

Result<void> applyStyleFile(const std::string &nameOrPath, MapOptions &options) {
    if (auto builtin = builtinStyle(nameOrPath)) return applyStyleJson(*builtin, options);
    auto text = readTextFile(nameOrPath, "style");
    if (!text) return tl::unexpected(text.error());
    auto ok = applyStyleJson(*text, options);
    if (!ok) return fail(ErrorCode::InvalidArgument, "--style: " + ok.error().message, nameOrPath);
    return {};
}

Result<View> parseView(const Args &args, const pack::Manifest *m) {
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
        const auto &b = m->origin.boundsM;
        target = glm::dvec3(0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3]), 0.0);
        frameDistance = 1.1 * std::max(b[2] - b[0], b[3] - b[1]);
    }
    if (args.has("look-at")) {
        auto xy = args.numbers("look-at", 2);
        if (!xy) return tl::unexpected(xy.error());
        target = glm::dvec3((*xy)[0], (*xy)[1], 0.0);
    }
    if (args.has("center")) { // geodetic: the same point for any set of packs
        if (args.has("look-at"))
            return fail(ErrorCode::InvalidArgument, "--center and --look-at: one of them");
        auto ll = args.numbers("center", 2);
        if (!ll) return tl::unexpected(ll.error());
        if (!(std::abs((*ll)[0]) <= 90.0) || !(std::abs((*ll)[1]) <= 180.0))
            return fail(ErrorCode::InvalidArgument, "--center LAT,LON: -90..90, -180..180 degrees");
        if (!m) return fail(ErrorCode::InvalidArgument, "--center needs a pack");
        const glm::dvec3 p = geodeticToEnu(m->origin.latDeg, m->origin.lonDeg, m->origin.heightM,
                                           (*ll)[0], (*ll)[1], m->origin.heightM);
        target = glm::dvec3(p.x, p.y, 0.0);
    }
    auto distance = args.number("distance", frameDistance);
    auto pitch = args.number("pitch", m ? 50.0 : 35.0);
    auto heading = args.number("heading", m ? 0.0 : 30.0);
    for (const auto *r : {&distance, &pitch, &heading})
        if (!*r) return tl::unexpected(r->error());
    if (*distance <= 0) return fail(ErrorCode::InvalidArgument, "--distance must be positive");
    if (*pitch < 0 || *pitch > 90) return fail(ErrorCode::InvalidArgument, "--pitch must be 0..90");
    v.camera = Camera::lookAt(target, *distance, *pitch, *heading);
    // Values are parsed here and validated in one place, MapRenderer::setOptions (the tool
    // reports its message); only the syntax of each value is checked here.
    MapOptions &o = v.options;
    if (auto style = args.get("style")) { // first: the view options below refine it
        if (auto r = applyStyleFile(*style, o); !r) return tl::unexpected(r.error());
    }
    if (auto r = parseEnum(args, "transition", o.loa.transition); !r)
        return tl::unexpected(r.error());
    if (auto r = parseEnum(args, "view", o.view.mode); !r) return tl::unexpected(r.error());
    if (auto r = parseEnum(args, "terrain", o.terrain.mode); !r) return tl::unexpected(r.error());
    if (auto r = parseEnum(args, "terrain-style", o.terrain.style); !r)
        return tl::unexpected(r.error());
    if (auto r = parseEnum(args, "gamma-mode", o.terrain.gammaMode); !r)
        return tl::unexpected(r.error());
    if (auto r = parseOnOff(args, "landmarks", o.landmarks.enabled); !r)
        return tl::unexpected(r.error());
    if (auto r = parseOnOff(args, "drape", o.terrain.drape); !r) return tl::unexpected(r.error());
    if (auto r = parseEnum(args, "lod-reference", o.loa.reference); !r)
        return tl::unexpected(r.error());
    if (auto r = parseEnum(args, "lens-cut", o.loa.lensCut); !r) return tl::unexpected(r.error());
    if (auto r = parseOnOff(args, "corridor", o.route.corridor); !r)
        return tl::unexpected(r.error());
    if (auto r = parseOnOff(args, "choremes", o.route.choremes); !r)
        return tl::unexpected(r.error());
    if (auto r = parseOnOff(args, "cages", o.landmarks.cages); !r) return tl::unexpected(r.error());
    if (auto r = parseEnum(args, "depth-cues", o.style.depthCues); !r)
        return tl::unexpected(r.error());
    if (auto r = parseOnOff(args, "labels", o.labels.enabled); !r) return tl::unexpected(r.error());
    if (auto r = parseOnOff(args, "pois", o.labels.pois); !r) return tl::unexpected(r.error());
    if (args.has("no-attribution")) o.labels.attribution = false;
    for (auto [name, field] :
         {std::pair{"label-size", &o.labels.sizePx}, {"pixel-ratio", &o.labels.devicePixelRatio}}) {
        auto x = args.number(name, double(*field));
        if (!x) return tl::unexpected(x.error());
        *field = float(*x);
    }
    if (args.has("corridor-m")) {
        auto c = args.number("corridor-m", 0.0);
        if (!c) return tl::unexpected(c.error());
        o.route.corridorHalfWidthM = *c;
    }
    if (auto r = parseOnOff(args, "clip-blocks", o.landmarks.clipBlocks); !r)
        return tl::unexpected(r.error());
    o.loa.snap = args.has("snap");
    if (args.has("colour-by-height")) o.style.colourByHeight = true;
    for (auto [name, field] : {std::pair{"bend-angle", &o.view.bendAngleDeg},
                               {"bend-radius", &o.view.bendRadiusM},
                               {"focus-distance", &o.view.focusDistanceM},
                               {"step-m", &o.terrain.stepM}}) {
        if (!args.has(name)) continue;
        auto x = args.number(name, 0.0);
        if (!x) return tl::unexpected(x.error());
        *field = *x;
    }
    if (args.has("d-start")) {
        auto ds = args.number("d-start", 0.0);
        if (!ds) return tl::unexpected(ds.error());
        o.landmarks.dStartOverrideM = float(*ds);
    }
    for (auto [name, field] : {std::pair{"levels", &o.terrain.levels},
                               {"index-every", &o.terrain.indexEvery},
                               {"max-landmarks", &o.landmarks.maxLandmarks}}) {
        auto x = args.integer(name, *field);
        if (!x) return tl::unexpected(x.error());
        *field = int(*x);
    }
    for (auto [name, field] :
         {std::pair{"terrain-error", &o.terrain.pixelError}, {"gamma", &o.terrain.gamma}}) {
        auto x = args.number(name, *field);
        if (!x) return tl::unexpected(x.error());
        *field = *x;
    }
    auto breathing = args.number("breathing", double(o.landmarks.breathing));
    if (!breathing) return tl::unexpected(breathing.error());
    o.landmarks.breathing = float(*breathing);
    if (args.has("lens")) {
        auto l = args.numbers("lens", 3);
        if (!l) return tl::unexpected(l.error());
        o.terrain.lensCentreEnu = glm::dvec2((*l)[0], (*l)[1]);
        o.terrain.lensRadiusM = (*l)[2];
        o.terrain.gammaMode = GammaMode::Lens;
    }
    if (args.has("loa")) {
        auto loa = args.integer("loa", 0);
        if (!loa) return tl::unexpected(loa.error());
        if (!m || *loa < 0 || std::size_t(*loa) >= m->loas.size())
            return fail(ErrorCode::InvalidArgument, "--loa out of range for this pack");
        // One LOA at every distance: its range covers everything, the others nothing.
        const float inf = std::numeric_limits<float>::max();
        v.options.loa.rangeOverrides.assign(m->loas.size(), {inf, inf, inf, inf});
        v.options.loa.rangeOverrides[std::size_t(*loa)] = {0.0f, 0.0f, inf, inf};
    }
    return v;
}

} // namespace loamap::tools
