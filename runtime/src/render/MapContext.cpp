// SPDX-License-Identifier: MIT
// An app's life: the GL context lost and restored, memory trimmed. The renderer's GL objects
// split in two: those made from the pack and the app's content (buildGl, here) and caches made
// when first drawn (tiles, stepped meshes, drape, sun's map, label quads). Losing the context
// forgets both without calling GL; the CPU state is kept, so the first complete frame after the
// restore is the frame the lost context would have drawn.
#include "render/MapRendererImpl.h"

#include <loamap/MapRenderer.h>

namespace loamap {

Result<void> MapRenderer::Impl::buildGl() {
    auto built = MapPrograms::build();
    if (!built) return tl::unexpected(built.error());
    programs = std::move(*built);
    blocks = gl::UniformBlocks();
    skyVao = gl::VertexArray();
    const pack::Manifest &m = pack->manifest();
    features->upload(m);
    shadowMap = std::make_unique<ShadowMap>();
    deform = std::make_unique<DeformationTexture>(features->idCount());
    if (terrainLod->empty()) ground = std::make_unique<GroundPass>(m.origin.boundsM, m.edgeWater);
    featureState = std::make_unique<FeatureStatePass>(features->idCount());
    roadLines = RoadLinesPass{};
    roadLines.set(m.roads);
    lineCoverM = roadLines.coveredWidths(m, features->idCount());
    labels->setMarkers(markers);
    return {};
}

void MapRenderer::Impl::forgetGl() {
    const gl::ContextLostScope gone;
    cache->forgetGpu();
    terrainPass = TerrainPass{};
    programs = MapPrograms{};
    blocks = gl::UniformBlocks(gl::NoCreate);
    skyVao = gl::VertexArray(gl::NoCreate);
    features->forgetGl();
    shadowMap.reset(), deform.reset(), ground.reset(), joinedGround.reset(), featureState.reset();
    lenses->forgetGl();
    labels->forgetGl();
    route.forgetGl();
    roadLines = RoadLinesPass{};
    puck = PuckPass{};
    idPass = IdPass{};
    drape = DrapeTexture{};
    drapeKey.reset(), shadowKey.reset(), sun.reset();
    dirty = true;
}

void MapRenderer::Impl::trimMemory(double keep) {
    keep = std::clamp(std::isfinite(keep) ? keep : 0.0, 0.0, 1.0);
    cache->trim(std::size_t(double(cache->gpuBytes()) * keep),
                std::size_t(double(cache->cpuBytes()) * keep));
    terrainPass.releaseMeshes(); // tessellated again from the tiles still resident
    if (keep == 0.0) {
        drape = DrapeTexture{};
        shadowMap = std::make_unique<ShadowMap>();
        drapeKey.reset(), shadowKey.reset();
        networkGround.reset();
    }
    dirty = true;
}

void MapRenderer::contextLost() {
    if (mImpl->contextLost) return;
    mImpl->forEachLayer([](MapRenderer &l) { l.contextLost(); });
    mImpl->forgetGl();
    mImpl->contextLost = true;
}

Result<void> MapRenderer::contextRestored() {
    if (!mImpl->contextLost) return {};
    if (auto built = mImpl->buildGl(); !built) return built;
    for (Impl::Layer &l : mImpl->layers)
        if (auto ok = l.map->contextRestored(); !ok) return ok;
    mImpl->contextLost = false;
    mImpl->dirty = true;
    return {};
}

bool MapRenderer::isContextLost() const noexcept { return mImpl->contextLost; }

void MapRenderer::trimMemory(double keep) {
    mImpl->forEachLayer([&](MapRenderer &l) { l.trimMemory(keep); });
    if (mImpl->contextLost) {
        const gl::ContextLostScope gone; // nothing on the GPU to free: the CPU caches only
        mImpl->trimMemory(keep);
        return;
    }
    mImpl->trimMemory(keep);
}

} // namespace loamap
