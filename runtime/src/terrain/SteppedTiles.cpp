// SPDX-License-Identifier: MIT
#include "SteppedTiles.h"

#include "gl/Interface.h"

#include <algorithm>
#include <chrono>
#include <cstddef>

namespace loamap {

namespace {

struct StepGpuVertex {
    float pos[3];
    float quantized;
    float normal[3];
    float stepNormal[3];
    std::uint32_t feature;
};
static_assert(sizeof(StepGpuVertex) == 44);

} // namespace

const SteppedTiles::Mesh &SteppedTiles::meshFor(std::uint32_t tile, const GpuTile &g,
                                                const Isovalues &iso, int indexEvery,
                                                double &tessellationMs) {
    auto &slot = mMeshes[tile];
    if (slot && slot->source == &g && slot->baseM == iso.baseM && slot->stepM == iso.stepM &&
        slot->indexEvery == indexEvery)
        return *slot;
    // Tessellation time is a reported statistic, not control flow.
    const auto t0 = std::chrono::steady_clock::now();
    const SteppedMesh m = tessellateSteps(g.cpuPositions, g.cpuIndices, iso, 2, g.cpuNormals);
    tessellationMs +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const std::uint32_t feature = g.cpuFeatureIds.empty() ? 0 : g.cpuFeatureIds.front();
    std::vector<StepGpuVertex> vs(m.vertices.size());
    for (std::size_t i = 0; i < vs.size(); ++i) {
        const StepVertex &s = m.vertices[i];
        vs[i] = {{s.positionEnu.x, s.positionEnu.y, s.positionEnu.z},
                 s.quantizedM,
                 {s.smoothNormal.x, s.smoothNormal.y, s.smoothNormal.z},
                 {s.normal.x, s.normal.y, s.normal.z},
                 feature};
    }
    auto out = std::make_unique<Mesh>();
    constexpr gl::VertexAttribute layout[] = {
        {gl::kAttrPosition, 3, GL_FLOAT, offsetof(StepGpuVertex, pos)},
        {gl::kAttrQuantized, 1, GL_FLOAT, offsetof(StepGpuVertex, quantized)},
        {gl::kAttrNormal, 3, GL_FLOAT, offsetof(StepGpuVertex, normal)},
        {gl::kAttrStepNormal, 3, GL_FLOAT, offsetof(StepGpuVertex, stepNormal)},
        {gl::kAttrFeature, 1, GL_UNSIGNED_INT, offsetof(StepGpuVertex, feature),
         gl::VertexRead::Integer}};
    out->mesh.upload(vs, layout, m.indices);
    out->baseM = iso.baseM;
    out->stepM = iso.stepM;
    out->indexEvery = indexEvery;
    out->source = &g;
    // Altitude label anchors: about three per tile side and index value.
    float x0 = 1e30f, x1 = -1e30f;
    for (const glm::vec3 &p : g.cpuPositions)
        x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
    out->anchors = indexContourAnchors(g.cpuPositions, g.cpuIndices, iso, indexEvery,
                                       std::max(double(x1 - x0) / 3.0, 1.0));
    slot = std::move(out);
    return *slot;
}

} // namespace loamap
