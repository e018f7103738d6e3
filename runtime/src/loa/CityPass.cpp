// SPDX-License-Identifier: MIT
#include "CityPass.h"

#include "gl/Draw.h"
#include "gl/Interface.h"

#include <algorithm>
#include <deque>
#include <span>

namespace loamap {

namespace {

void drawWhole(const CityDraw &v, FrameStats &st) {
    const IndexRange &r = v.whole;
    v.gpu->mesh.vao.bind();
    gl::drawBoundRange(GLsizei(r.count), std::size_t(r.first));
    gl::unbindVertexArray();
    st.drawCalls++;
    st.triangles += std::uint64_t(r.count / 3);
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

namespace {

// A tile's share for one program: the plain one, or the one that cuts per pixel (lenses cut per
// fragment, landmark zones clip blocks). `ranges` null: the whole tile.
struct SplitDraw {
    const CityDraw *tile;
    int cut; // 0 plain, 1 cutting
    const PassRanges *ranges;
};

// A fragment stage that may discard costs a software rasterizer its early depth test: only the
// tiles a lens cuts per pixel, and within the others only the blocks a landmark's zone may clip,
// take the cutting program. `store` holds the ranges (a deque: references to them stay valid).
template <class AlphaOf>
std::vector<SplitDraw> splitByCut(const std::vector<CityDraw> &tiles, const pack::Manifest &m,
                                  const LoaOptions &o, const CityInputs &in, const CityWeights &w,
                                  const AlphaOf &alphaOf, bool translucentColours,
                                  std::deque<PassRanges> &store) {
    const auto candidate = [&](std::uint32_t id) { // a block a landmark's zone may clip
        return std::binary_search(in.floorBlocks.begin(), in.floorBlocks.end(), id);
    };
    const auto clips = [&](const CityDraw &t) {
        if (in.floorBlocks.empty()) return false;
        if (t.runs.empty()) return true;
        for (const FeatureRun &r : t.runs)
            if (candidate(r.feature)) return true;
        return false;
    };
    store.clear();
    std::vector<SplitDraw> out;
    const auto weigh = [&](const CityDraw &t, std::span<const FeatureRun> runs, int cut,
                           const auto &alpha) {
        passRanges(runs, alpha, translucentColours, store.emplace_back());
        out.push_back({&t, cut, &store.back()});
    };
    for (const CityDraw &t : tiles) {
        const bool lensed = loa::tileMeetsRegions(m.tiles[t.tile].boundsM, w.lenses);
        const bool ranged =
            w.features && o.featureRanges && !t.runs.empty() && (!lensed || w.lensWeights);
        const bool lensCut = lensed && o.lensCut == LensCut::Fragment;
        if (!ranged) {
            out.push_back({&t, lensCut || clips(t) ? 1 : 0, nullptr});
            continue;
        }
        if (lensCut || !clips(t)) {
            weigh(t, t.runs, lensCut ? 1 : 0, alphaOf);
            continue;
        }
        // Runs in their order, grouped by program: the tile draws in the order it would whole.
        const std::span<const FeatureRun> runs = t.runs;
        for (std::size_t i = 0; i < runs.size();) {
            const bool cut = candidate(runs[i].feature);
            std::size_t j = i + 1;
            while (j < runs.size() && candidate(runs[j].feature) == cut)
                ++j;
            weigh(t, runs.subspan(i, j - i), cut ? 1 : 0, alphaOf);
            i = j;
        }
    }
    return out;
}

// Draws `draws` in order, switching programs as they change; `translucent` picks the ranges.
void drawSplit(const CityPrograms &p, const std::vector<SplitDraw> &draws, bool translucent,
               FrameStats &st) {
    int current = -1;
    for (const SplitDraw &d : draws) {
        const std::vector<IndexRange> *ranges =
            d.ranges ? (translucent ? &d.ranges->translucent : &d.ranges->opaque) : nullptr;
        if (ranges && ranges->empty()) continue;
        if (d.cut != current) (d.cut ? p.cut : p.plain).use();
        current = d.cut;
        drawRanged({{d.tile, ranges}}, st);
    }
}

} // namespace

void drawCity(const CityPrograms &p, std::vector<CityDraw> tiles, const pack::Manifest &m,
              const LoaOptions &o, const CityInputs &in, const CityWeights &w, FrameStats &st) {
    for (const gl::Program *q : {&p.plain, &p.cut}) {
        setCityUniforms(*q, in);
        q->set("u_blendPass", LOAMAP_PASS_OPAQUE);
        q->set("u_blockFloor", 0);
    }
    std::sort(tiles.begin(), tiles.end(),
              [](const CityDraw &a, const CityDraw &b) { return a.nearM < b.nearM; });
    // Each feature's alpha as the vertex stage will weigh it, and the ranges of each pass.
    std::deque<PassRanges> store;
    std::vector<SplitDraw> draws = splitByCut(tiles, m, o, in, w, alphaWeigher(m, o, w),
                                              hasTranslucentColours(*in.style), store);
    // Pass 1: everything at full contribution, opaque, front to back (early depth reject).
    gl::setPassState(gl::PassState::Opaque);
    drawSplit(p, draws, false, st);
    // Where a zone clips a block, its floor: the blocks a zone may clip, flattened onto the
    // ground after the roofs, which hide it (early depth rejection) except where the zones
    // cut them (a landmark stands in its street, not on a hole). Tiles with blocks only.
    if (!in.floorBlocks.empty()) {
        std::vector<std::vector<IndexRange>> floorRanges(tiles.size());
        std::vector<RangedDraw> floors;
        for (std::size_t i = 0; i < tiles.size(); ++i) {
            const CityDraw &t = tiles[i];
            if (t.lastLoa < 1) continue; // buildings only
            for (const FeatureRun &r : t.runs) {
                if (!std::binary_search(in.floorBlocks.begin(), in.floorBlocks.end(), r.feature))
                    continue;
                auto &v = floorRanges[i];
                if (!v.empty() && v.back().first + v.back().count == r.range.first)
                    v.back().count += r.range.count;
                else
                    v.push_back(r.range);
            }
            // A tile without runs is drawn whole; one whose runs hold no such block not at all.
            if (t.runs.empty() || !floorRanges[i].empty())
                floors.push_back({&t, t.runs.empty() ? nullptr : &floorRanges[i]});
        }
        // Without a discard (no lens cuts per fragment) the roofs hide the floors early.
        const gl::Program &floor = p.floor ? *p.floor : p.cut;
        if (p.floor) setCityUniforms(floor, in);
        floor.use();
        floor.set("u_blendPass", LOAMAP_PASS_OPAQUE);
        floor.set("u_blockFloor", 1);
        floor.set(
            "u_blockFloorColor",
            glm::vec4(glm::vec3(in.style->kindColours[std::size_t(pack::FeatureKind::Block)]) *
                          kBlockFloorShade,
                      1.0f));
        drawRanged(floors, st);
        floor.set("u_blockFloor", 0);
    }
    // Pass 2: translucent fragments of LOAs in transition, back to front, no depth writes, so
    // fading items blend over the opaque scene. Only tiles whose distance interval meets a
    // blend zone of their LOA take part, and of those only the fading features' ranges. In
    // the vertical transition buildings and blocks grow and sink (alpha 0 or 1), but shared
    // features (roads, areas, landmarks) still fade here rather than pop.
    if (w.snap < 1.0f) {
        std::erase_if(draws, [&](const SplitDraw &d) {
            return !loa::spanMeetsBlendZone(m, o, d.tile->loa, d.tile->lastLoa, d.tile->nearM,
                                            d.tile->farM) &&
                   !loa::tileMeetsRegions(m.tiles[d.tile->tile].boundsM, w.lenses);
        });
        std::stable_sort(draws.begin(), draws.end(), [](const SplitDraw &a, const SplitDraw &b) {
            return a.tile->farM > b.tile->farM;
        });
        for (const gl::Program *q : {&p.plain, &p.cut}) {
            q->use();
            q->set("u_blendPass", LOAMAP_PASS_TRANSLUCENT);
        }
        gl::setPassState(gl::PassState::Translucent);
        drawSplit(p, draws, true, st);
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
    std::deque<PassRanges> store;
    const std::vector<SplitDraw> split = splitByCut(tiles, m, o, in, w, casts, false, store);
    // By program (fragments cut per pixel or not) and by whether the CPU chose the casters.
    std::vector<RangedDraw> draws[2][2];
    for (const SplitDraw &d : split)
        draws[d.cut][d.ranges ? 1 : 0].push_back({d.tile, d.ranges ? &d.ranges->opaque : nullptr});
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
