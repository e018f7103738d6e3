// SPDX-License-Identifier: MIT
#include "Hud.h"

#include "gl/Draw.h"

#include <glm/glm.hpp>

#include <cstring>
#include <vector>

// stb_easy_font is a header with static functions: no separate implementation unit.
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#endif
#include <stb/stb_easy_font.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace loamap::view {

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

struct Hud::Gl {
    explicit Gl(gl::Program p) : program(std::move(p)) {}
    gl::Program program;
    gl::VertexArray vao;
    gl::Buffer vertices{GL_ARRAY_BUFFER};
};

Hud::Hud(std::unique_ptr<Gl> g) : mGl(std::move(g)) {}
Hud::~Hud() = default;

Result<std::unique_ptr<Hud>> Hud::create() {
    auto program = gl::Program::build("hud", kVertex, kFragment);
    if (!program) return tl::unexpected(program.error());
    return std::unique_ptr<Hud>(new Hud(std::make_unique<Gl>(std::move(*program))));
}

void Hud::draw(const std::string &text, int width, int height, float scale) {
    if (text.empty()) return;
    // stb_easy_font: 4 vertices (x, y, z, rgba8) per quad; two triangles each, in pixels.
    std::vector<char> quads(text.size() * 300 + 1024);
    // stb_easy_font indexes its table by byte - 32 unchecked: only printable ASCII may reach it.
    // Each other UTF-8 code point becomes one '?' (continuation bytes are dropped).
    std::vector<char> mutableText;
    for (char ch : text) {
        const auto u = static_cast<unsigned char>(ch);
        if (ch == '\n' || (u >= 32 && u < 127))
            mutableText.push_back(ch);
        else if (u < 0x80 || u >= 0xC0)
            mutableText.push_back('?');
    }
    mutableText.push_back('\0');
    const int n = stb_easy_font_print(0.0f, 0.0f, mutableText.data(), nullptr, quads.data(),
                                      int(quads.size()));
    const float margin = 6.0f * scale;
    const float w = float(stb_easy_font_width(mutableText.data())) * scale + 2.0f * margin;
    const float h = float(stb_easy_font_height(mutableText.data())) * scale + 2.0f * margin;
    std::vector<float> tris{0, 0, w, 0, w, h, 0, 0, w, h, 0, h}; // the panel first
    for (int q = 0; q < n; ++q) {
        float v[4][2];
        for (int k = 0; k < 4; ++k) {
            float xyz[3];
            std::memcpy(xyz, quads.data() + (q * 4 + k) * 16, sizeof xyz);
            v[k][0] = margin + xyz[0] * scale;
            v[k][1] = margin + xyz[1] * scale;
        }
        for (int k : {0, 1, 2, 0, 2, 3})
            tris.insert(tris.end(), {v[k][0], v[k][1]});
    }
    gl::setViewport({0, 0, width, height});
    gl::setPassState(gl::PassState::Overlay2D);
    Gl &g = *mGl;
    g.program.use();
    g.program.set("u_viewport", glm::vec2(float(width), float(height)));
    g.vertices.setData(tris.data(), tris.size() * sizeof(float), GL_STREAM_DRAW);
    g.vao.bind();
    g.vao.attribute(g.vertices, 0, 2, GL_FLOAT, false, 0, 0);
    gl::VertexArray::unbind();
    g.program.set("u_colour", glm::vec4(0.05f, 0.07f, 0.1f, 0.72f));
    gl::drawArrays(g.vao, 0, 6);
    g.program.set("u_colour", glm::vec4(1.0f));
    gl::drawArrays(g.vao, 6, GLsizei(tris.size() / 2 - 6));
    gl::setPassState(gl::PassState::Opaque);
}

} // namespace loamap::view
