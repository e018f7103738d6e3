// SPDX-License-Identifier: MIT
#include "gl/Draw.h"

#include <loamap/testing/PixelOverlay.h>

namespace loamap::testing {

namespace {

constexpr const char *kVertex = R"(#version 300 es
layout(location = 0) in vec2 a_px;
uniform vec2 u_viewport;
void main() {
    gl_Position = vec4(a_px / u_viewport * vec2(2.0, -2.0) + vec2(-1.0, 1.0), 0.0, 1.0);
}
)";

constexpr const char *kFragment = R"(#version 300 es
precision mediump float;
uniform vec4 u_colour;
out vec4 o_colour;
void main() { o_colour = u_colour; }
)";

} // namespace

struct PixelOverlay::Gl {
    explicit Gl(gl::Program p) : program(std::move(p)) {}
    gl::Program program;
    gl::VertexArray vao;
    gl::Buffer vertices{GL_ARRAY_BUFFER};
};

PixelOverlay::PixelOverlay(std::unique_ptr<Gl> g) : mGl(std::move(g)) {}
PixelOverlay::~PixelOverlay() = default;

Result<std::unique_ptr<PixelOverlay>> PixelOverlay::create() {
    auto program = gl::Program::build("pixel_overlay", kVertex, kFragment);
    if (!program) return tl::unexpected(program.error());
    return std::unique_ptr<PixelOverlay>(
        new PixelOverlay(std::make_unique<Gl>(std::move(*program))));
}

void PixelOverlay::draw(std::span<const Run> runs, int width, int height) {
    std::vector<float> xy;
    for (const Run &r : runs)
        xy.insert(xy.end(), r.xyPx.begin(), r.xyPx.end());
    if (xy.empty()) return;
    gl::setViewport({0, 0, width, height});
    gl::setPassState(gl::PassState::Overlay2D);
    Gl &g = *mGl;
    g.program.use();
    g.program.set("u_viewport", glm::vec2(float(width), float(height)));
    g.vertices.setData(xy.data(), xy.size() * sizeof(float), GL_STREAM_DRAW);
    g.vao.bind();
    g.vao.attribute(g.vertices, 0, 2, GL_FLOAT, false, 0, 0);
    gl::VertexArray::unbind();
    GLint first = 0;
    for (const Run &r : runs) {
        const auto count = GLsizei(r.xyPx.size() / 2);
        g.program.set("u_colour", r.colour);
        if (count > 0) gl::drawArrays(g.vao, first, count);
        first += count;
    }
    gl::setPassState(gl::PassState::Opaque);
}

} // namespace loamap::testing
