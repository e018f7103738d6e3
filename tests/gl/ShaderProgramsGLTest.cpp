// SPDX-License-Identifier: MIT
// Every embedded program compiles and links on the driver at hand (Mesa in CI), and a broken
// shader reports the compiler's message with the program's name.
#include "gl/Interface.h"
#include "gl/Objects.h"
#include "render/RenderHarness.h"

#include <loamap/shaders/all.h>

#include <gtest/gtest.h>

using namespace loamap;

namespace {
using shaders::ProgramSource;
constexpr auto& kPrograms = shaders::kAllPrograms;
} // namespace

TEST(ShaderProgramsGLTest, AllProgramsCompileAndLink) {
    ASSERT_NE(test::sharedHeadless(4, 4), nullptr);
    for (const ProgramSource& p : kPrograms) {
        EXPECT_TRUE(p.vertex.starts_with("#version 300 es\n")) << p.name;
        EXPECT_TRUE(p.fragment.starts_with("#version 300 es\n")) << p.name;
        auto program = gl::Program::build(p.name, p.vertex, p.fragment);
        ASSERT_TRUE(program) << program.error().describe();
    }
}

TEST(ShaderProgramsGLTest, MeshProgramHasExpectedUniformsAndAttributes) {
    ASSERT_NE(test::sharedHeadless(4, 4), nullptr);
    auto program =
        gl::Program::build(shaders::mesh::kName, shaders::mesh::kVertex, shaders::mesh::kFragment);
    ASSERT_TRUE(program);
    for (const char* u : {"u_model", "u_viewProj", "u_lightDirEnu", "u_ambient"})
        EXPECT_GE(program->uniform(u), 0) << u;
    EXPECT_EQ(glGetAttribLocation(program->id(), "a_position"), GLint(gl::kAttrPosition));
    EXPECT_EQ(glGetAttribLocation(program->id(), "a_normal"), GLint(gl::kAttrNormal));
    EXPECT_EQ(glGetAttribLocation(program->id(), "a_color"), GLint(gl::kAttrColor));
}

TEST(ShaderProgramsGLTest, BrokenShaderReportsCompilerLog) {
    ASSERT_NE(test::sharedHeadless(4, 4), nullptr);
    const char* broken = "#version 300 es\nprecision mediump float;\nout vec4 o;\n"
                         "void main() { o = vec4(undeclared_thing); }\n";
    auto program = gl::Program::build("broken_on_purpose", shaders::mesh::kVertex, broken);
    ASSERT_FALSE(program);
    EXPECT_EQ(program.error().code, ErrorCode::Shader);
    EXPECT_NE(program.error().message.find("broken_on_purpose"), std::string::npos);
    EXPECT_NE(program.error().message.find("fragment"), std::string::npos);
    EXPECT_NE(program.error().message.find("undeclared_thing"), std::string::npos)
        << program.error().message;
}
