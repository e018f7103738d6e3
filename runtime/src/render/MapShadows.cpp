// SPDX-License-Identifier: MIT
// Depth cues (thesis 3.9.3): the sun's depth map of the frame's casters (blocks, buildings,
// landmarks and terrain), redrawn only when its draws change, and the view's frame block that
// reads it.
#include "render/MapRendererImpl.h"

namespace loamap {

namespace {

// The kinds that stand up and cast: roads, water and green areas lie on the ground.
constexpr std::uint32_t kCasterKinds =
    (1u << LOAMAP_KIND_BUILDING) | (1u << LOAMAP_KIND_BLOCK) | (1u << LOAMAP_KIND_LANDMARK);

// Receivers look the map up this many texels out along their normal (no self-shadowing).
constexpr double kNormalOffsetTexels = 1.5;

} // namespace

void MapRenderer::Impl::renderShadows(Frame &f, int width, int height) {
    sun.reset();
    if (options.style.depthCues != DepthCues::Shadows || options.style.shadowStrength <= 0.0f ||
        (f.city.empty() && f.terrain.empty()))
        return;
    const pack::Manifest &m = pack->manifest();
    const auto &b = m.origin.boundsM;
    // The casters' heights: the ground, the highest roof and the enlarged landmarks' tops.
    double bottom = 0.0, top = cityTopM;
    if (!terrainLod->empty()) {
        bottom = std::min(bottom, double(m.terrain.minM));
        top = std::max(top, double(m.terrain.maxM));
    }
    for (const LandmarkState &l : landmarks.active())
        if (const pack::Feature *ft = pack::findFeature(m, l.featureId))
            top = std::max(top, double(ft->baseM) + double(ft->heightM) * double(l.scale));
    top = std::ceil((top + 1.0) / 50.0) * 50.0; // in steps: a changing landmark keeps the map
    bottom = std::floor((bottom - 1.0) / 50.0) * 50.0;
    const double cap = 0.5 * std::hypot(b[2] - b[0], b[3] - b[1]);
    const double radius = shadowRadiusM(camera.distanceM(), std::max(cap, 50.0));
    const int size = ShadowMap::sizeFor(width, height);
    const SunView view = sunView(glm::dvec3(options.style.towardsLightEnu),
                                 glm::dvec2(camera.targetEnu), radius, bottom, top, size);
    sun = view;
    PassKey key = passKey(f, {view.disc[0], view.disc[1], view.disc[2], view.texelM}, size);
    for (const TerrainPass::Tile &t : f.terrain)
        key.tiles.push_back(t.index | 0x80000000u);
    if (shadowKey && *shadowKey == key) return; // the map holds this frame's shadows
    shadowKey = std::move(key);
    ++shadowRenders;
    gl::FrameBlock fb = frameBlock(camera, 1.0, options.style, Bend{});
    const glm::mat4 vp(view.viewProj);
    std::copy_n(&vp[0][0], 16, fb.viewProj);
    blocks.setFrame(fb);
    blocks.setBend(bendBlock(Bend{}));
    blocks.bind();
    shadowMap->render(size, [&] {
        if (!f.terrain.empty())
            terrainPass.draw(programs.terrainShadow, f.terrain, m.terrain, options.terrain,
                             options.style, f.stats, nullptr, gl::PassState::ShadowCaster);
        gl::setPassState(gl::PassState::ShadowCaster);
        drawCityCasters(programs.cityShadowPlain, programs.cityShadow, f.city, m, options.loa,
                        cityInputs(kCasterKinds),
                        {features.get(), reference(), f.snap, f.lenses,
                         f.lensWeights ? &*f.lensWeights : nullptr, f.bend},
                        f.stats);
    });
    blocks.setBend(bendBlock(f.bend)); // bindViewFrame restores the frame block
}

void MapRenderer::Impl::bindViewFrame(const Frame &f, int width, int height) {
    gl::FrameBlock fb = frameBlock(camera, double(width) / height, options.style, f.bend);
    if (sun) {
        const glm::mat4 lookup(sun->lookup);
        std::copy_n(&lookup[0][0], 16, fb.shadowMatrix);
        fb.shadow[0] = options.style.shadowStrength;
        fb.shadow[2] = float(kNormalOffsetTexels * sun->texelM);
        for (int i = 0; i < 3; ++i)
            fb.shadowDisc[i] = float(sun->disc[i]);
    }
    blocks.setFrame(fb);
    blocks.bind();
    shadowMap->texture(!sun).bind(LOAMAP_TEX_SHADOW);
}

} // namespace loamap
