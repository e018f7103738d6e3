// SPDX-License-Identifier: MIT
#include "Feedback.h"

#include <cstring>

namespace loamap::gl {

std::vector<float> captureFeedback(const Program &program, const VertexArray &vao, int count,
                                   int floatsPerPoint) {
    const std::size_t bytes = std::size_t(count) * std::size_t(floatsPerPoint) * sizeof(float);
    Buffer out(GL_TRANSFORM_FEEDBACK_BUFFER);
    out.setData(nullptr, bytes, GL_STATIC_READ);
    program.use();
    vao.bind();
    glEnable(GL_RASTERIZER_DISCARD);
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, out.id());
    glBeginTransformFeedback(GL_POINTS);
    glDrawArrays(GL_POINTS, 0, count);
    glEndTransformFeedback();
    glDisable(GL_RASTERIZER_DISCARD);
    VertexArray::unbind();
    std::vector<float> result;
    if (const void *p =
            glMapBufferRange(GL_TRANSFORM_FEEDBACK_BUFFER, 0, GLsizeiptr(bytes), GL_MAP_READ_BIT)) {
        result.resize(std::size_t(count) * std::size_t(floatsPerPoint));
        std::memcpy(result.data(), p, bytes);
        glUnmapBuffer(GL_TRANSFORM_FEEDBACK_BUFFER);
    }
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);
    return result;
}

} // namespace loamap::gl
