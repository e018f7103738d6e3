// SPDX-License-Identifier: MIT
#include "gl/Draw.h"
#include "gl/GlCheck.h"
#include "gl/Interface.h"
#include "gl/Objects.h"
#include "render/FrameUniforms.h"

#include <loamap/shaders/mesh.h>
#include <loamap/testing/MeshRenderer.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cstddef>
#include <vector>

namespace loamap {

namespace {

struct PlacedMesh {
    gl::Mesh mesh;
    glm::dvec3 originEnu{0.0};
};

} // namespace

struct Renderer::Impl {
    gl::Program mesh{gl::NoCreate};
    gl::UniformBlocks blocks;
    std::vector<PlacedMesh> meshes;
    LightSettings light;
    RenderStats stats;
};

Renderer::Renderer(std::unique_ptr<Impl> impl) : mImpl(std::move(impl)) {}
Renderer::~Renderer() = default;

Result<std::unique_ptr<Renderer>> Renderer::create() {
    auto impl = std::make_unique<Impl>();
    auto program =
        gl::Program::build(shaders::mesh::kName, shaders::mesh::kVertex, shaders::mesh::kFragment);
    if (!program) return tl::unexpected(program.error());
    if (auto ok = gl::UniformBlocks::attach(*program); !ok) return tl::unexpected(ok.error());
    impl->mesh = std::move(*program);
    return std::unique_ptr<Renderer>(new Renderer(std::move(impl)));
}

std::uint32_t Renderer::addMesh(const MeshData &mesh, glm::dvec3 originEnu) {
    PlacedMesh &g = mImpl->meshes.emplace_back();
    g.originEnu = originEnu;
    constexpr gl::VertexAttribute layout[] = {
        {gl::kAttrPosition, 3, GL_FLOAT, offsetof(Vertex, position)},
        {gl::kAttrNormal, 3, GL_FLOAT, offsetof(Vertex, normal)},
        {gl::kAttrColor, 4, GL_UNSIGNED_BYTE, offsetof(Vertex, color), gl::VertexRead::Normalized}};
    g.mesh.upload(mesh.vertices, layout, mesh.indices);
    return static_cast<std::uint32_t>(mImpl->meshes.size() - 1);
}

void Renderer::clearMeshes() { mImpl->meshes.clear(); }

void Renderer::setLight(const LightSettings &light) { mImpl->light = light; }

void Renderer::render(const Camera &camera, int width, int height) {
    Impl &d = *mImpl;
    d.stats = {};
    gl::beginOpaqueFrame(width, height, d.light.clearColor);

    d.mesh.use();
    MapStyle style;
    style.towardsLightEnu = d.light.towardsLightEnu;
    style.ambient = d.light.ambient;
    d.blocks.setFrame(frameBlock(camera, static_cast<double>(width) / height, style, Bend{}));
    d.blocks.bind();
    for (const PlacedMesh &m : d.meshes) {
        d.mesh.set("u_model", glm::mat4(glm::translate(glm::dmat4(1.0), m.originEnu)));
        gl::drawTriangles(m.mesh.vao, m.mesh.indexCount);
        d.stats.drawCalls++;
        d.stats.triangles += static_cast<std::uint64_t>(m.mesh.indexCount / 3);
        d.stats.gpuBytes += m.mesh.bytes();
    }
    LOAMAP_GL_CHECK("Renderer::render");
}

const RenderStats &Renderer::stats() const noexcept { return mImpl->stats; }

} // namespace loamap
