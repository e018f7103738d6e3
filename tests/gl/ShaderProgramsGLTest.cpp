// SPDX-License-Identifier: MIT
// Every embedded program compiles and links on the driver at hand (Mesa in CI), and a broken
// shader reports the compiler's message with the program's name.
#include "gl/Draw.h"
#include "gl/Interface.h"
#include "gl/Objects.h"
#include "gl/UniformBlocks.h"
#include "render/RenderHarness.h"

#include <loamap/shaders/all.h>

#include <gtest/gtest.h>

#include <cstddef>

using namespace loamap;

class ShaderProgramsGLTest : public test::GlTest {};

namespace {
using shaders::ProgramSource;
constexpr auto &kPrograms = shaders::kAllPrograms;
} // namespace

TEST_F(ShaderProgramsGLTest, AllProgramsCompileAndLink) {
    target(4, 4);
    for (const ProgramSource &p : kPrograms) {
        EXPECT_TRUE(p.vertex.starts_with("#version 300 es\n")) << p.name;
        EXPECT_TRUE(p.fragment.starts_with("#version 300 es\n")) << p.name;
        auto program = gl::Program::build(p.name, p.vertex, p.fragment);
        ASSERT_TRUE(program) << program.error().describe();
    }
}

TEST_F(ShaderProgramsGLTest, MeshProgramHasExpectedUniformsAndAttributes) {
    target(4, 4);
    auto program =
        gl::Program::build(shaders::mesh::kName, shaders::mesh::kVertex, shaders::mesh::kFragment);
    ASSERT_TRUE(program);
    EXPECT_GE(program->uniform("u_model"), 0);
    EXPECT_NE(program->uniformBlock("FrameBlock"), GL_INVALID_INDEX);
    EXPECT_EQ(glGetAttribLocation(program->id(), "a_position"), GLint(gl::kAttrPosition));
    EXPECT_EQ(glGetAttribLocation(program->id(), "a_normal"), GLint(gl::kAttrNormal));
    EXPECT_EQ(glGetAttribLocation(program->id(), "a_color"), GLint(gl::kAttrColor));
}

TEST_F(ShaderProgramsGLTest, BrokenShaderReportsCompilerLog) {
    target(4, 4);
    const char *broken = "#version 300 es\nprecision mediump float;\nout vec4 o;\n"
                         "void main() { o = vec4(undeclared_thing); }\n";
    auto program = gl::Program::build("broken_on_purpose", shaders::mesh::kVertex, broken);
    ASSERT_FALSE(program);
    EXPECT_EQ(program.error().code, ErrorCode::Shader);
    EXPECT_NE(program.error().message.find("broken_on_purpose"), std::string::npos);
    EXPECT_NE(program.error().message.find("fragment"), std::string::npos);
    EXPECT_NE(program.error().message.find("undeclared_thing"), std::string::npos)
        << program.error().message;
}

// The driver's std140 offsets of every block member equal the C++ mirrors' offsetof, in every
// program that declares the block, and every program's blocks attach to the shared bindings.
TEST_F(ShaderProgramsGLTest, UniformBlockOffsetsMatchTheCppMirrors) {
    target(4, 4);
    struct Member {
        const char *block;
        const char *name;
        std::size_t offset;
    };
    const Member members[] = {
        {"FrameBlock", "u_viewProj", offsetof(gl::FrameBlock, viewProj)},
        {"FrameBlock", "u_eyeEnu", offsetof(gl::FrameBlock, eyeEnu)},
        {"FrameBlock", "u_lightDirEnu", offsetof(gl::FrameBlock, lightDirEnu)},
        {"FrameBlock", "u_ambient", offsetof(gl::FrameBlock, ambient)},
        {"LoaBlock", "u_loaRange[0]", offsetof(gl::LoaBlock, range)},
        {"LoaBlock", "u_loaCount", offsetof(gl::LoaBlock, count)},
        {"LoaBlock", "u_transition", offsetof(gl::LoaBlock, transition)},
        {"LoaBlock", "u_snap", offsetof(gl::LoaBlock, snap)},
        {"BendBlock", "u_bendEnabled", offsetof(gl::BendBlock, enabled)},
        {"BendBlock", "u_bendOrigin", offsetof(gl::BendBlock, origin)},
        {"BendBlock", "u_bendForward", offsetof(gl::BendBlock, forward)},
        {"BendBlock", "u_bendParams", offsetof(gl::BendBlock, params)},
        {"LandmarkBlock", "u_lmCentre[0]", offsetof(gl::LandmarkBlock, centre)},
        {"LandmarkBlock", "u_lmCount", offsetof(gl::LandmarkBlock, count)},
        {"LandmarkBlock", "u_lmParams", offsetof(gl::LandmarkBlock, params)},
    };
    int checked = 0;
    for (const ProgramSource &p : kPrograms) {
        auto program = gl::Program::build(p.name, p.vertex, p.fragment);
        ASSERT_TRUE(program) << program.error().describe();
        EXPECT_TRUE(gl::UniformBlocks::attach(*program)) << p.name;
        for (const Member &m : members) {
            if (program->uniformBlock(m.block) == GL_INVALID_INDEX) continue;
            const GLint offset = program->uniformOffset(m.name);
            if (offset < 0) continue; // member not active in this program
            EXPECT_EQ(std::size_t(offset), m.offset) << p.name << " " << m.block << "." << m.name;
            ++checked;
        }
    }
    EXPECT_GT(checked, 20); // the map program alone uses most members
}
