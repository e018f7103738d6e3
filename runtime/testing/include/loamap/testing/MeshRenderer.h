// SPDX-License-Identifier: MIT
#pragma once

#include <loamap/Camera.h>
#include <loamap/Result.h>
#include <loamap/testing/Mesh.h>

#include <cstdint>
#include <memory>

namespace loamap {

/** Directional + ambient light and the background. */
struct LightSettings {
    glm::vec3 towardsLightEnu{-0.4f, -0.6f, 0.7f}; ///< direction to the light (normalised on use)
    float ambient = 0.35f;
    glm::vec4 clearColor{0.92f, 0.94f, 0.96f, 1.0f};
};

/** Counters from the last render() call (metric probes for tests, not timings). */
struct RenderStats {
    std::uint32_t drawCalls = 0;
    std::uint64_t triangles = 0;
    std::uint64_t gpuBytes = 0; ///< bytes in vertex and index buffers owned by the renderer
};

/**
 * Draws lit, coloured meshes with a perspective camera into whatever framebuffer is bound.
 *
 * Thread rules: create, use and destroy on the thread whose GL ES 3 context is current.
 * The application owns the context and the framebuffer.
 */
class Renderer {
  public:
    /** Compiles the programs. Fails with a Shader or Environment error (with the log). */
    static Result<std::unique_ptr<Renderer>> create();
    ~Renderer();
    Renderer(const Renderer &) = delete;
    Renderer &operator=(const Renderer &) = delete;

    /** Uploads a mesh placed at `originEnu`; returns its handle. */
    std::uint32_t addMesh(const MeshData &mesh, glm::dvec3 originEnu = glm::dvec3(0.0));
    /** Drops every mesh. */
    void clearMeshes();

    void setLight(const LightSettings &light);

    /** Clears and draws all meshes into the bound framebuffer's `width` x `height` viewport. */
    void render(const Camera &camera, int width, int height);

    const RenderStats &stats() const noexcept;

  private:
    struct Impl;
    explicit Renderer(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> mImpl;
};

} // namespace loamap
