// SPDX-License-Identifier: MIT
// RAII wrappers for the GL objects loamap uses. This folder is the only code in the runtime
// that creates or deletes GL objects (STYLE.md section 5).
#pragma once

#include "Handle.h"

#include <loamap/Result.h>

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace loamap::gl {

struct BufferDeleter {
    static void destroy(GLuint id) noexcept { glDeleteBuffers(1, &id); }
};
struct VertexArrayDeleter {
    static void destroy(GLuint id) noexcept { glDeleteVertexArrays(1, &id); }
};
struct TextureDeleter {
    static void destroy(GLuint id) noexcept { glDeleteTextures(1, &id); }
};
struct FramebufferDeleter {
    static void destroy(GLuint id) noexcept { glDeleteFramebuffers(1, &id); }
};
struct RenderbufferDeleter {
    static void destroy(GLuint id) noexcept { glDeleteRenderbuffers(1, &id); }
};
struct ProgramDeleter {
    static void destroy(GLuint id) noexcept { glDeleteProgram(id); }
};

/** Sets the viewport, clears colour (to `clear`) and depth, and sets the opaque-pass state:
 *  depth test LEQUAL with writes, back faces culled, no blending. */
void beginOpaqueFrame(int width, int height, const float clear[4]);
/** The opaque-pass state of beginOpaqueFrame and its viewport, without clearing: a frame that
 *  another draw began. */
void continueOpaqueFrame(int width, int height);
template <typename Vec4> void beginOpaqueFrame(int width, int height, const Vec4 &clear) {
    const float c[4] = {clear[0], clear[1], clear[2], clear[3]};
    beginOpaqueFrame(width, height, c);
}

/** A buffer object bound to one target (GL_ARRAY_BUFFER, GL_ELEMENT_ARRAY_BUFFER, ...). */
class Buffer : public Handle<BufferDeleter> {
  public:
    using Handle::Handle;
    explicit Buffer(GLenum target);
    static Buffer wrap(GLuint id, GLenum target) { return Buffer(id, target, false); }

    void bind() const;
    /** Replaces the whole store with `bytes` bytes from `data` (may be null). */
    void setData(const void *data, std::size_t bytes, GLenum usage = GL_STATIC_DRAW);
    /** Writes `bytes` bytes at `offset`; the range must lie inside the current store. */
    void setSubData(std::size_t offset, const void *data, std::size_t bytes);
    std::size_t size() const noexcept { return mSize; }
    GLenum target() const noexcept { return mTarget; }

  private:
    Buffer(GLuint id, GLenum target, bool owned) : Handle(id, owned), mTarget(target) {}
    GLenum mTarget = GL_ARRAY_BUFFER;
    std::size_t mSize = 0;
};

/** A vertex array object. */
class VertexArray : public Handle<VertexArrayDeleter> {
  public:
    using Handle::Handle;
    VertexArray();
    void bind() const;
    /** Binds no vertex array (so later buffer binds cannot change this one). */
    static void unbind();
    /** Float attribute `location` from the bound GL_ARRAY_BUFFER `buffer`. */
    void attribute(const Buffer &buffer, GLuint location, GLint components, GLenum type,
                   bool normalized, GLsizei stride, std::size_t offset);
    /** Integer attribute (glVertexAttribIPointer). */
    void attributeInt(const Buffer &buffer, GLuint location, GLint components, GLenum type,
                      GLsizei stride, std::size_t offset);
};

/** A 2D texture. */
class Texture : public Handle<TextureDeleter> {
  public:
    using Handle::Handle;
    Texture();
    void bind(GLuint unit) const;
    /** Allocates level 0 with `internalFormat` and uploads `pixels` (may be null). */
    void image2D(GLint internalFormat, GLsizei width, GLsizei height, GLenum format, GLenum type,
                 const void *pixels);
    void setFilter(GLenum minFilter, GLenum magFilter);
    void setWrap(GLenum wrapS, GLenum wrapT);
    /** A depth texture read through a sampler2DShadow: the lookup compares its reference
     *  with the texel (passes where it is <=); with GL_LINEAR filtering the GPU blends the
     *  four nearest comparisons. */
    void setDepthCompare();
    /** Replaces rows [y, y + height) of level 0 (full width) from `pixels`. */
    void subImageRows(GLint y, GLsizei width, GLsizei height, GLenum format, GLenum type,
                      const void *pixels);
    /** Tightly packed rows for the next uploads (GL_UNPACK_ALIGNMENT 1). */
    static void setTightUnpacking();
};

/** A renderbuffer (depth or colour attachment storage). */
class Renderbuffer : public Handle<RenderbufferDeleter> {
  public:
    using Handle::Handle;
    Renderbuffer(GLenum internalFormat, GLsizei width, GLsizei height);
};

/** A framebuffer object. `wrap()` adopts an app's FBO without owning it. */
class Framebuffer : public Handle<FramebufferDeleter> {
  public:
    using Handle::Handle;
    Framebuffer();
    static Framebuffer wrap(GLuint id) { return Framebuffer(id, false); }
    void bind(GLenum target = GL_FRAMEBUFFER) const;
    void attach(GLenum attachment, const Renderbuffer &rb);
    void attach(GLenum attachment, const Texture &tex);
    /** No colour buffer is drawn or read: a depth-only target. */
    void depthOnly();
    /** Ok, or an Environment error naming the incomplete status. */
    Result<void> checkComplete() const;

  private:
    Framebuffer(GLuint id, bool owned) : Handle(id, owned) {}
};

/** A linked program with a uniform-location cache. */
class Program : public Handle<ProgramDeleter> {
  public:
    using Handle::Handle;
    /**
     * Compiles and links. On failure the Shader error carries `name`, the stage and the
     * driver's log.
     */
    static Result<Program> build(std::string_view name, std::string_view vertexSource,
                                 std::string_view fragmentSource,
                                 const std::vector<const char *> &feedbackVaryings = {});
    void use() const;
    /** Location of a uniform, -1 when inactive (cached per name). */
    GLint uniform(const char *name) const;
    /** Sets a uniform of the program in use (no-op when inactive). */
    void set(const char *name, int value) const;
    void set(const char *name, float value) const;
    void set(const char *name, const glm::vec2 &value) const;
    void set(const char *name, const glm::vec3 &value) const;
    void set(const char *name, const glm::vec4 &value) const;
    void set(const char *name, const glm::mat4 &value) const;
    /** Arrays: `count` floats, vec3 or vec4 from `values` (count, 3 * count or 4 * count
     *  floats). */
    void setFloatArray(const char *name, const float *values, int count) const;
    void setVec3Array(const char *name, const float *values, int count) const;
    void setVec4Array(const char *name, const float *values, int count) const;
    /** Binds `texture` to `unit` and points sampler `name` at it. */
    void setTexture(const char *name, const Texture &texture, GLuint unit) const;
    /** Byte offset of uniform `name` inside its block, -1 when inactive or not in a block. */
    GLint uniformOffset(const char *name) const;
    /** Index of a uniform block, GL_INVALID_INDEX when absent. */
    GLuint uniformBlock(const char *name) const;
    const std::string &name() const noexcept { return mName; }
    /** Exchanges the two programs (names, uniform caches). */
    void swap(Program &other) noexcept {
        std::swap(static_cast<Handle &>(*this), static_cast<Handle &>(other));
        mName.swap(other.mName);
        mUniforms.swap(other.mUniforms);
    }

  private:
    Program(GLuint id, std::string name) : Handle(id, true), mName(std::move(name)) {}
    std::string mName;
    mutable std::unordered_map<std::string, GLint> mUniforms;
};

/** How a vertex shader reads an attribute: as floats, as integers scaled to [-1, 1] or [0, 1],
 *  or as integers (glVertexAttribIPointer). */
enum class VertexRead { Float, Normalized, Integer };

/** One attribute of an interleaved vertex: its location, its `components` of `type` at `offset`
 *  bytes into the vertex, and how the shader reads them. */
struct VertexAttribute {
    GLuint location;
    GLint components;
    GLenum type;
    std::size_t offset;
    VertexRead read = VertexRead::Float;
};

/** A vertex array with its vertex and 32-bit index buffers: every indexed mesh on the GPU (city
 *  and terrain tiles, stepped terrain, the ground grid, the route ribbon, the label quads, the
 *  test renderer's meshes). */
struct Mesh {
    // Made by the first upload: an empty mesh calls no GL (it may be made, moved and dropped
    // while the context is lost).
    Buffer vertices{NoCreate};
    Buffer indices{NoCreate};
    VertexArray vao{NoCreate};
    GLsizei indexCount = 0;

    /** Replaces both buffers: `vertexBytes` bytes of interleaved vertices `stride` bytes apart,
     *  read through `layout`, and `triangleIndices`. Leaves no vertex array bound. */
    void upload(const void *vertexData, std::size_t vertexBytes, GLsizei stride,
                std::span<const VertexAttribute> layout,
                std::span<const std::uint32_t> triangleIndices, GLenum usage = GL_STATIC_DRAW);
    template <typename Vertex>
    void upload(const std::vector<Vertex> &vertexData, std::span<const VertexAttribute> layout,
                std::span<const std::uint32_t> triangleIndices, GLenum usage = GL_STATIC_DRAW) {
        upload(vertexData.data(), vertexData.size() * sizeof(Vertex), GLsizei(sizeof(Vertex)),
               layout, triangleIndices, usage);
    }
    /** Bytes in the two buffers. */
    std::size_t bytes() const noexcept { return vertices.size() + indices.size(); }
};

} // namespace loamap::gl
