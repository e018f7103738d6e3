// SPDX-License-Identifier: MIT
#include "Hud.h"

#include <GLES3/gl3.h>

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

GLuint compile(GLenum type, const char *source, std::string &log) {
    const GLuint s = glCreateShader(type);
    glShaderSource(s, 1, &source, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char buf[1024] = {};
        glGetShaderInfoLog(s, sizeof buf, nullptr, buf);
        log = buf;
        glDeleteShader(s);
        return 0;
    }
    return s;
}

} // namespace

Result<std::unique_ptr<Hud>> Hud::create() {
    std::unique_ptr<Hud> h(new Hud());
    std::string log;
    const GLuint vs = compile(GL_VERTEX_SHADER, kVertex, log);
    const GLuint fs = vs ? compile(GL_FRAGMENT_SHADER, kFragment, log) : 0;
    if (!vs || !fs) return fail(ErrorCode::Shader, "HUD shader: " + log);
    h->mProgram = glCreateProgram();
    glAttachShader(h->mProgram, vs);
    glAttachShader(h->mProgram, fs);
    glLinkProgram(h->mProgram);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(h->mProgram, GL_LINK_STATUS, &ok);
    if (!ok) return fail(ErrorCode::Shader, "HUD program does not link");
    h->mViewportLoc = glGetUniformLocation(h->mProgram, "u_viewport");
    h->mColourLoc = glGetUniformLocation(h->mProgram, "u_colour");
    glGenVertexArrays(1, &h->mVao);
    glGenBuffers(1, &h->mVbo);
    return h;
}

Hud::~Hud() {
    if (mVbo) glDeleteBuffers(1, &mVbo);
    if (mVao) glDeleteVertexArrays(1, &mVao);
    if (mProgram) glDeleteProgram(mProgram);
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
    glViewport(0, 0, width, height);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glUseProgram(mProgram);
    glUniform2f(mViewportLoc, float(width), float(height));
    glBindVertexArray(mVao);
    glBindBuffer(GL_ARRAY_BUFFER, mVbo);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(tris.size() * sizeof(float)), tris.data(),
                 GL_STREAM_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
    glUniform4f(mColourLoc, 0.05f, 0.07f, 0.1f, 0.72f);
    glDrawArrays(GL_TRIANGLES, 0, 6);
    glUniform4f(mColourLoc, 1.0f, 1.0f, 1.0f, 1.0f);
    glDrawArrays(GL_TRIANGLES, 6, GLsizei(tris.size() / 2 - 6));
    glBindVertexArray(0);
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
}

} // namespace loamap::view
