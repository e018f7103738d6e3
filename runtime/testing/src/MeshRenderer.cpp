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

struct GpuMesh {
    gl::Buffer vertices{GL_ARRAY_BUFFER};
    gl::Buffer indices{GL_ELEMENT_ARRAY_BUFFER};
    gl::VertexArray vao;
    GLsizei indexCount = 0;
    glm::dvec3 originEnu{0.0};
};

} // namespace

struct Renderer::Impl {
    gl::Program mesh{gl::NoCreate};
    gl::UniformBlocks blocks;
    std::vector<GpuMesh> meshes;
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
    GpuMesh &g = mImpl->meshes.emplace_back();
    g.originEnu = originEnu;
    g.indexCount = static_cast<GLsizei>(mesh.indices.size());
    g.vao.bind();
    g.vertices.setData(mesh.vertices.data(), mesh.vertices.size() * sizeof(Vertex));
    constexpr auto stride = static_cast<GLsizei>(sizeof(Vertex));
    g.vao.attribute(g.vertices, gl::kAttrPosition, 3, GL_FLOAT, false, stride,
                    offsetof(Vertex, position));
    g.vao.attribute(g.vertices, gl::kAttrNormal, 3, GL_FLOAT, false, stride,
                    offsetof(Vertex, normal));
    g.vao.attribute(g.vertices, gl::kAttrColor, 4, GL_UNSIGNED_BYTE, true, stride,
                    offsetof(Vertex, color));
    g.indices.setData(mesh.indices.data(), mesh.indices.size() * sizeof(std::uint32_t));
    gl::VertexArray::unbind();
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
    for (const GpuMesh &m : d.meshes) {
        d.mesh.set("u_model", glm::mat4(glm::translate(glm::dmat4(1.0), m.originEnu)));
        gl::drawTriangles(m.vao, m.indexCount);
        d.stats.drawCalls++;
        d.stats.triangles += static_cast<std::uint64_t>(m.indexCount / 3);
        d.stats.gpuBytes += m.vertices.size() + m.indices.size();
    }
    LOAMAP_GL_CHECK("Renderer::render");
}

const RenderStats &Renderer::stats() const noexcept { return mImpl->stats; }

} // namespace loamap
