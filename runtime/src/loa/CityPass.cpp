// SPDX-License-Identifier: MIT
#include "CityPass.h"

#include "gl/Draw.h"
#include "gl/Interface.h"

#include <algorithm>

namespace loamap {

namespace {

void drawWhole(const CityDraw &v, FrameStats &st) {
    gl::drawTriangles(v.gpu->mesh.vao, v.gpu->mesh.indexCount);
    st.drawCalls++;
    st.triangles += std::uint64_t(v.gpu->mesh.indexCount / 3);
}

// A tile and, when its features are weighed, the ranges of the pass drawing it.
struct RangedDraw {
    const CityDraw *tile;
    const std::vector<IndexRange> *ranges; // null: the whole tile
};

void drawRanged(const std::vector<RangedDraw> &draws, FrameStats &st) {
    for (const RangedDraw &d : draws) {
        if (!d.ranges) {
            drawWhole(*d.tile, st);
            continue;
        }
        if (d.ranges->empty()) continue;
        gl::drawTriangleRanges(d.tile->gpu->mesh.vao, *d.ranges);
        st.drawCalls += std::uint32_t(d.ranges->size());
        for (const IndexRange &r : *d.ranges)
            st.triangles += r.count / 3;
    }
}

// A block's floor is its colour a little darker, as a ground in its shade.
constexpr float kBlockFloorShade = 0.88f;

bool hasTranslucentColours(const MapStyle &s) {
    bool any = false;
    for (const glm::vec4 &c : s.kindColours)
        any = any || c.a < 0.999f;
    for (const glm::vec4 &c : s.roadColours)
        any = any || c.a < 0.999f;
    return any;
}

} // namespace

void setCityUniforms(const gl::Program &p, const CityInputs &in) {
    p.use();
    const MapStyle &s = *in.style;
    p.set("u_colourByHeight", s.colourByHeight ? 1 : 0);
    p.set("u_heightLow", s.heightLow);
    p.set("u_heightHigh", s.heightHigh);
    p.set("u_heightTopM", s.heightTopM);
    p.set("u_outlineShade", s.outlineShade);
    static_assert(std::tuple_size_v<decltype(s.kindColours)> == LOAMAP_KIND_COUNT);
    static_assert(std::tuple_size_v<decltype(s.roadColours)> == LOAMAP_ROAD_CLASS_COUNT);
    p.setVec4Array("u_kindColor", &s.kindColours[0].x, LOAMAP_KIND_COUNT);
    p.setVec4Array("u_roadColor", &s.roadColours[0].x, LOAMAP_ROAD_CLASS_COUNT);
    p.setTexture("u_features", *in.features, LOAMAP_TEX_FEATURES);
    p.setTexture("u_deform", *in.deform, LOAMAP_TEX_DEFORM);
    p.set("u_kindMask", int(in.kindMask & 0x7FFFFFFFu));
    if (in.lensFields) p.setTexture("u_lensFields", *in.lensFields, LOAMAP_TEX_LENS_FIELDS);
    if (in.featureState) p.setTexture("u_featureState", *in.featureState, LOAMAP_TEX_FEATURE_STATE);
}

namespace {

// Each feature's alpha as the vertex stage will weigh it (CityWeights::features set).
auto alphaWeigher(const pack::Manifest &m, const LoaOptions &o, const CityWeights &w) {
    std::vector<loa::Range> ranges;
    for (std::uint32_t k = 0; k < m.loas.size() && k < LOAMAP_MAX_LOAS; ++k)
        ranges.push_back(loa::rangeOf(m, o, k));
    return [ranges = std::move(ranges), &o, &w](std::uint32_t id) {
        if (id >= w.features->idCount()) return 1.0f; // unknown: both passes, the shader decides
        const glm::vec2 c = w.features->centre(id);
        const float d =
            float(glm::distance(w.eyeEnu, glm::dvec3(c.x, c.y, w.features->ground(id))));
        const FeatureSpan &span = w.features->span(id);
        const float snap = std::max(w.snap, loa::bentSnap(w.bend, glm::dvec2(c)));
        if (!w.lensWeights || w.lensWeights->empty())
            return loa::featureAlpha(ranges, span, d, snap, o.transition);
        // As the shaders: the lenses weigh the contribution, the vertical transition then
        // shows a building or block whole or not at all.
        bool ambiguous = false;
        float a = loa::featureAlpha(ranges, span, d, snap, TransitionMode::Alpha);
        a = w.lensWeights->alpha(id, a, loa::dominantLoa(ranges, d), ambiguous);
        const bool block =
            span.kind == pack::FeatureKind::Building || span.kind == pack::FeatureKind::Block;
        if (o.transition == TransitionMode::Vertical && block) a = a > 0.0f ? 1.0f : 0.0f;
        return ambiguous ? 0.999f : a; // near a lens edge: both passes, the shader decides
    };
}

} // namespace

void drawCity(const gl::Program &p, std::vector<CityDraw> tiles, const pack::Manifest &m,
              const LoaOptions &o, const CityInputs &in, const CityWeights &w, FrameStats &st) {
    setCityUniforms(p, in);
    std::sort(tiles.begin(), tiles.end(),
              [](const CityDraw &a, const CityDraw &b) { return a.nearM < b.nearM; });
    // Each feature's alpha as the vertex stage will weigh it, and the ranges of each pass.
    const bool translucentColours = hasTranslucentColours(*in.style);
    const auto alphaOf = alphaWeigher(m, o, w);
    std::vector<PassRanges> passes(tiles.size());
    std::vector<RangedDraw> opaque, blending;
    for (std::size_t i = 0; i < tiles.size(); ++i) {
        const bool lensed = loa::tileMeetsRegions(m.tiles[tiles[i].tile].boundsM, w.lenses);
        const bool ranged = w.features && o.featureRanges && !tiles[i].gpu->runs.empty() &&
                            (!lensed || w.lensWeights);
        if (ranged) passRanges(tiles[i].gpu->runs, alphaOf, translucentColours, passes[i]);
        opaque.push_back({&tiles[i], ranged ? &passes[i].opaque : nullptr});
        blending.push_back({&tiles[i], ranged ? &passes[i].translucent : nullptr});
    }
    // Pass 1: everything at full contribution, opaque, front to back (early depth reject).
    p.set("u_blendPass", LOAMAP_PASS_OPAQUE);
    p.set("u_blockFloor", 0);
    gl::setPassState(gl::PassState::Opaque);
    drawRanged(opaque, st);
    // Where a zone clips a block, its floor: the blocks a zone may clip, flattened onto the
    // ground after the roofs, which hide it (early depth rejection) except where the zones
    // cut them (a landmark stands in its street, not on a hole). Tiles with blocks only.
    if (!in.floorBlocks.empty()) {
        std::vector<std::vector<IndexRange>> floorRanges(opaque.size());
        std::vector<RangedDraw> floors;
        for (std::size_t i = 0; i < opaque.size(); ++i) {
            const CityDraw &t = *opaque[i].tile;
            if (t.lastLoa < 1) continue; // buildings only
            for (const FeatureRun &r : t.gpu->runs) {
                if (!std::binary_search(in.floorBlocks.begin(), in.floorBlocks.end(), r.feature))
                    continue;
                auto &v = floorRanges[i];
                if (!v.empty() && v.back().first + v.back().count == r.range.first)
                    v.back().count += r.range.count;
                else
                    v.push_back(r.range);
            }
            // A tile without runs is drawn whole; one whose runs hold no such block not at all.
            if (t.gpu->runs.empty() || !floorRanges[i].empty())
                floors.push_back({&t, t.gpu->runs.empty() ? nullptr : &floorRanges[i]});
        }
        p.set("u_blockFloor", 1);
        p.set("u_blockFloorColor",
              glm::vec4(glm::vec3(in.style->kindColours[std::size_t(pack::FeatureKind::Block)]) *
                            kBlockFloorShade,
                        1.0f));
        drawRanged(floors, st);
        p.set("u_blockFloor", 0);
    }
    // Pass 2: translucent fragments of LOAs in transition, back to front, no depth writes, so
    // fading items blend over the opaque scene. Only tiles whose distance interval meets a
    // blend zone of their LOA take part, and of those only the fading features' ranges. In
    // the vertical transition buildings and blocks grow and sink (alpha 0 or 1), but shared
    // features (roads, areas, landmarks) still fade here rather than pop.
    if (w.snap < 1.0f) {
        std::erase_if(blending, [&](const RangedDraw &d) {
            return !loa::spanMeetsBlendZone(m, o, d.tile->loa, d.tile->lastLoa, d.tile->nearM,
                                            d.tile->farM) &&
                   !loa::tileMeetsRegions(m.tiles[d.tile->tile].boundsM, w.lenses);
        });
        std::sort(blending.begin(), blending.end(), [](const RangedDraw &a, const RangedDraw &b) {
            return a.tile->farM > b.tile->farM;
        });
        p.set("u_blendPass", LOAMAP_PASS_TRANSLUCENT);
        gl::setPassState(gl::PassState::Translucent);
        drawRanged(blending, st);
        gl::setPassState(gl::PassState::Opaque);
    }
}

void drawCityCasters(const gl::Program &plain, const gl::Program &cut,
                     const std::vector<CityDraw> &tiles, const pack::Manifest &m,
                     const LoaOptions &o, const CityInputs &in, const CityWeights &w,
                     FrameStats &st) {
    // A feature casts where the id pass shows it: half its contribution or more.
    const auto alphaOf = alphaWeigher(m, o, w);
    const auto casts = [&](std::uint32_t id) {
        const bool kind = id >= w.features->idCount() ||
                          (in.kindMask >> unsigned(w.features->span(id).kind) & 1u) != 0;
        return kind && alphaOf(id) >= 0.5f ? 1.0f : 0.0f;
    };
    const auto candidate = [&](std::uint32_t id) { // a block a landmark's zone may clip
        return std::binary_search(in.floorBlocks.begin(), in.floorBlocks.end(), id);
    };
    const auto clips = [&](const CityDraw &t) {
        if (in.floorBlocks.empty()) return false;
        if (t.gpu->runs.empty()) return true;
        for (const FeatureRun &r : t.gpu->runs)
            if (candidate(r.feature)) return true;
        return false;
    };
    // Per tile: the ranges of its casters for the plain program and for the cutting one.
    std::vector<PassRanges> plainRanges(tiles.size()), cutRanges(tiles.size());
    // By program (fragments cut per pixel or not) and by whether the CPU chose the casters.
    std::vector<RangedDraw> draws[2][2];
    for (std::size_t i = 0; i < tiles.size(); ++i) {
        const CityDraw &t = tiles[i];
        const bool lensed = loa::tileMeetsRegions(m.tiles[t.tile].boundsM, w.lenses);
        const bool ranged =
            w.features && o.featureRanges && !t.gpu->runs.empty() && (!lensed || w.lensWeights);
        const bool lensCut = lensed && o.lensCut == LensCut::Fragment;
        if (!ranged) {
            const bool perPixel = lensCut || clips(t);
            draws[perPixel][0].push_back({&t, nullptr});
            continue;
        }
        if (lensCut || !clips(t)) {
            passRanges(t.gpu->runs, casts, false, (lensCut ? cutRanges : plainRanges)[i]);
            draws[lensCut][1].push_back({&t, &(lensCut ? cutRanges : plainRanges)[i].opaque});
            continue;
        }
        // Only the blocks a zone may clip take the cutting program.
        passRanges(
            t.gpu->runs, [&](std::uint32_t id) { return candidate(id) ? 0.0f : casts(id); }, false,
            plainRanges[i]);
        passRanges(
            t.gpu->runs, [&](std::uint32_t id) { return candidate(id) ? casts(id) : 0.0f; }, false,
            cutRanges[i]);
        draws[0][1].push_back({&t, &plainRanges[i].opaque});
        draws[1][1].push_back({&t, &cutRanges[i].opaque});
    }
    // A fragment stage that may discard costs a software rasterizer its early depth test:
    // only tiles a lens or a landmark's zone may cut per pixel take that program.
    for (const int perPixel : {0, 1}) {
        const gl::Program &p = perPixel ? cut : plain;
        if (draws[perPixel][0].empty() && draws[perPixel][1].empty()) continue;
        setCityUniforms(p, in);
        for (const int ranged : {1, 0}) {
            p.set("u_checkKinds", ranged ? 0 : 1); // a whole tile's kinds are checked per vertex
            drawRanged(draws[perPixel][ranged], st);
        }
    }
}

void drawCityIds(const gl::Program &p, const std::vector<CityDraw> &tiles, const CityInputs &in,
                 FrameStats &st) {
    setCityUniforms(p, in);
    p.set("u_blendPass", LOAMAP_PASS_ALL);
    p.set("u_blockFloor", 0);
    for (const CityDraw &v : tiles)
        drawWhole(v, st);
}

} // namespace loamap
