// SPDX-License-Identifier: MIT
#include "Draw.h"

#include "GlCheck.h"

#include <algorithm>
#include <cstring>

namespace loamap::gl {

void drawTriangles(const VertexArray &vao, GLsizei indexCount) {
    if (indexCount == 0) return;
    vao.bind();
    glDrawElements(GL_TRIANGLES, indexCount, GL_UNSIGNED_INT, nullptr);
    glBindVertexArray(0);
}

void drawBoundRange(GLsizei indexCount, std::size_t firstIndex) {
    glDrawElements(GL_TRIANGLES, indexCount, GL_UNSIGNED_INT,
                   reinterpret_cast<const void *>(firstIndex * sizeof(std::uint32_t)));
}

void unbindVertexArray() { glBindVertexArray(0); }

void constantAttribute(GLuint location, float x) { glVertexAttrib1f(location, x); }

void constantAttribute(GLuint location, float x, float y, float z) {
    glVertexAttrib3f(location, x, y, z);
}

void drawArrays(const VertexArray &vao, GLint first, GLsizei count) {
    vao.bind();
    glDrawArrays(GL_TRIANGLES, first, count);
    glBindVertexArray(0);
}

void drawFullScreenTriangle(const VertexArray &vao) {
    vao.bind();
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
}

void setPassState(PassState state) {
    if (state == PassState::ShadowCaster) {
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LEQUAL);
        glDepthMask(GL_TRUE);
        glDisable(GL_BLEND);
        glDisable(GL_CULL_FACE);
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(2.0f, 4.0f);
        return;
    }
    glDisable(GL_POLYGON_OFFSET_FILL);
    if (state == PassState::Overlay2D) {
        glDisable(GL_DEPTH_TEST);
        glDepthMask(GL_FALSE);
        glEnable(GL_BLEND);
        glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
        glDisable(GL_CULL_FACE);
        return;
    }
    if (state == PassState::Background) {
        glDisable(GL_DEPTH_TEST);
        glDepthMask(GL_FALSE);
        glDisable(GL_BLEND);
        glDisable(GL_CULL_FACE);
        return;
    }
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(state == PassState::OverlayBehind ? GL_GREATER : GL_LEQUAL);
    if (state == PassState::OverlayInFront || state == PassState::OverlayBehind) {
        glEnable(GL_BLEND);
        glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
        glDepthMask(GL_FALSE);
        glDisable(GL_CULL_FACE);
        return;
    }
    if (state == PassState::Translucent) {
        glEnable(GL_BLEND);
        // Straight alpha for colour; alpha accumulates as coverage.
        glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
        glDepthMask(GL_FALSE);
    } else {
        glDisable(GL_BLEND);
        glDepthMask(GL_TRUE);
    }
    if (state == PassState::TwoSided)
        glDisable(GL_CULL_FACE);
    else
        glEnable(GL_CULL_FACE);
}

Viewport currentViewport() {
    GLint v[4] = {0, 0, 0, 0};
    glGetIntegerv(GL_VIEWPORT, v);
    return {v[0], v[1], v[2], v[3]};
}

void setViewport(const Viewport &v) { glViewport(v.x, v.y, v.width, v.height); }

void setPlainWriteState() {
    glDisable(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    glDisable(GL_CULL_FACE);
}

GLuint boundFramebuffer() {
    GLint id = 0;
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &id);
    return GLuint(id);
}

void bindFramebuffer(GLuint id) { glBindFramebuffer(GL_FRAMEBUFFER, id); }

void finish() { glFinish(); }

std::vector<std::uint8_t> readBoundTopDown(int width, int height) {
    const std::size_t row = std::size_t(width) * 4;
    std::vector<std::uint8_t> px(row * std::size_t(height));
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    for (int y = 0; y < height / 2; ++y) // GL rows are bottom-up
        std::swap_ranges(px.begin() + std::ptrdiff_t(y * row),
                         px.begin() + std::ptrdiff_t((y + 1) * row),
                         px.begin() + std::ptrdiff_t((height - 1 - y) * row));
    return px;
}

std::vector<std::uint8_t> readPixels(const Framebuffer &fbo, int x, int y, int width, int height) {
    const GLuint previous = boundFramebuffer();
    fbo.bind(GL_READ_FRAMEBUFFER);
    std::vector<std::uint8_t> px(std::size_t(width) * std::size_t(height) * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(x, y, width, height, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    bindFramebuffer(previous);
    return px;
}

UniformBlocks::UniformBlocks() {
    // Every block starts zeroed (no lenses, no landmarks): a program may read a block that
    // this frame never set, and a buffer without storage would fail the draw.
    for (std::size_t i = 0; i < std::size(kBlocks); ++i) {
        const std::vector<std::uint8_t> zeros(kBlocks[i].size, 0);
        upload(i, zeros.data(), zeros.size());
    }
}

void UniformBlocks::upload(std::size_t slot, const void *data, std::size_t bytes) {
    std::vector<std::uint8_t> &last = mLast[slot];
    if (last.size() == bytes && std::memcmp(last.data(), data, bytes) == 0) return;
    mBuffers[slot].setData(data, bytes, GL_DYNAMIC_DRAW);
    last.assign(static_cast<const std::uint8_t *>(data),
                static_cast<const std::uint8_t *>(data) + bytes);
}

void UniformBlocks::bind() const {
    for (std::size_t i = 0; i < std::size(kBlocks); ++i)
        glBindBufferBase(GL_UNIFORM_BUFFER, kBlocks[i].binding, mBuffers[i].id());
}

Result<void> UniformBlocks::attach(const Program &program) {
    for (const BlockInfo &b : kBlocks) {
        const GLuint index = program.uniformBlock(b.name);
        if (index == GL_INVALID_INDEX) continue; // this program does not use the block
        GLint size = 0;
        glGetActiveUniformBlockiv(program.id(), index, GL_UNIFORM_BLOCK_DATA_SIZE, &size);
        if (std::size_t(size) > b.size || std::size_t(size) + 16 <= b.size) // may omit tail padding
            return fail(ErrorCode::Shader, "program '" + program.name() + "': " + b.name + " is " +
                                               std::to_string(size) + " bytes, the C++ mirror " +
                                               std::to_string(b.size));
        glUniformBlockBinding(program.id(), index, b.binding);
    }
    return {};
}

} // namespace loamap::gl
