// SPDX-License-Identifier: MIT
#include "TerrainPass.h"

#include "gl/Draw.h"
#include "gl/Interface.h"

namespace loamap {

Isovalues isovaluesFor(const pack::TerrainInfo &t, const TerrainOptions &o) {
    Isovalues iso =
        o.stepM ? Isovalues{t.minM, *o.stepM} : isovaluesForLevels(t.minM, t.maxM, o.levels);
    if (o.isoBaseM) iso.baseM = *o.isoBaseM;
    return iso;
}

void TerrainPass::draw(const gl::Program &p, const std::vector<Tile> &tiles,
                       const pack::TerrainInfo &terr, const TerrainOptions &o,
                       const MapStyle &style, FrameStats &st, const DrapeTexture *drape,
                       gl::PassState state) {
    mAnchors.clear();
    if (tiles.empty()) return;
    const bool isStepped = o.mode == TerrainMode::Stepped;
    const Isovalues iso = isovaluesFor(terr, o);
    p.use();
    p.set("u_stepped", isStepped ? 1 : 0);
    p.set("u_gammaMode", int(o.gammaMode));
    p.set("u_gamma", float(o.gamma));
    p.set("u_gammaRangeM", glm::vec2(float(o.gammaNearM), float(o.gammaFarM)));
    mLens.update({o.lensCentreEnu, o.lensRadiusM, o.lensSoftnessM}, terr.boundsM);
    p.setTexture("u_lens", mLens.texture(), LOAMAP_TEX_LENS);
    p.set("u_lensBoundsM",
          glm::vec4(terr.boundsM[0], terr.boundsM[1], terr.boundsM[2], terr.boundsM[3]));
    p.set("u_terrainStyle", int(o.style));
    p.setVec3Array("u_ramp", &style.terrainRamp[0].x, int(style.terrainRamp.size()));
    p.set("u_heightRangeM", glm::vec2(terr.minM, terr.maxM));
    p.set("u_isoBaseStepM", glm::vec2(float(iso.baseM), float(iso.stepM)));
    p.set("u_indexEvery", o.indexEvery);
    p.set("u_drape", drape ? 1 : 0);
    if (drape) {
        const auto &r = drape->regionM();
        p.setTexture("u_drapeTex", drape->texture(), LOAMAP_TEX_DRAPE);
        p.set("u_drapeBoundsM", glm::vec4(float(r[0]), float(r[1]), float(r[2]), float(r[3])));
    }
    gl::setPassState(state); // skirts and walls are seen from both sides at grazing angles
    for (const Tile &t : tiles) {
        GLsizei count = t.gpu->mesh.indexCount;
        if (isStepped) {
            const SteppedTiles::Mesh &s =
                mStepped.meshFor(t.index, *t.gpu, iso, o.indexEvery, st.tessellationMs);
            count = s.mesh.indexCount;
            for (std::size_t k = 0; k < s.anchors.size() && k < 4096; ++k)
                mAnchors.push_back({(t.index << 12) | std::uint32_t(k), s.anchors[k].pointEnu,
                                    s.anchors[k].valueM});
            gl::drawTriangles(s.mesh.vao, count);
        } else {
            t.gpu->mesh.vao.bind();
            gl::constantAttribute(gl::kAttrQuantized, 0.0f);
            gl::constantAttribute(gl::kAttrStepNormal, 0.0f, 0.0f, 1.0f);
            gl::drawTriangles(t.gpu->mesh.vao, count);
        }
        st.drawCalls++;
        st.terrainTiles++;
        st.terrainTriangles += std::uint64_t(count / 3);
        st.triangles += std::uint64_t(count / 3);
    }
    gl::setPassState(gl::PassState::Opaque);
}

} // namespace loamap
