// SPDX-License-Identifier: MIT
#include "CityPass.h"

#include "gl/Draw.h"
#include "gl/Interface.h"

#include <algorithm>

namespace loamap {

namespace {

void drawTiles(const std::vector<CityDraw> &tiles, FrameStats &st) {
    for (const CityDraw &v : tiles) {
        gl::drawTriangles(v.gpu->vao, v.gpu->indexCount);
        st.drawCalls++;
        st.triangles += std::uint64_t(v.gpu->indexCount / 3);
    }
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
}

void drawCity(const gl::Program &p, std::vector<CityDraw> tiles, const pack::Manifest &m,
              const LoaOptions &o, const CityInputs &in, FrameStats &st) {
    setCityUniforms(p, in);
    // Pass 1: everything at full contribution, opaque, front to back (early depth reject).
    std::sort(tiles.begin(), tiles.end(),
              [](const CityDraw &a, const CityDraw &b) { return a.nearM < b.nearM; });
    p.set("u_blendPass", LOAMAP_PASS_OPAQUE);
    gl::setPassState(gl::PassState::Opaque);
    drawTiles(tiles, st);
    // Pass 2: translucent fragments of LOAs in transition, back to front, no depth writes, so
    // fading items blend over the opaque scene. Only tiles whose distance interval meets a
    // blend zone of their LOA take part.
    if (o.transition == TransitionMode::Alpha && !o.snap) {
        std::vector<CityDraw> blending;
        for (const CityDraw &v : tiles)
            if (loa::spanMeetsBlendZone(m, o, v.loa, v.lastLoa, v.nearM, v.farM))
                blending.push_back(v);
        std::sort(blending.begin(), blending.end(),
                  [](const CityDraw &a, const CityDraw &b) { return a.farM > b.farM; });
        p.set("u_blendPass", LOAMAP_PASS_TRANSLUCENT);
        gl::setPassState(gl::PassState::Translucent);
        drawTiles(blending, st);
        gl::setPassState(gl::PassState::Opaque);
    }
}

void drawCityIds(const gl::Program &p, const std::vector<CityDraw> &tiles, const CityInputs &in,
                 FrameStats &st) {
    setCityUniforms(p, in);
    p.set("u_blendPass", LOAMAP_PASS_ALL);
    drawTiles(tiles, st);
}

} // namespace loamap
