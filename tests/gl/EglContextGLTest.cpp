// SPDX-License-Identifier: MIT
#include "render/RenderHarness.h"

#include <loamap/platform/EglContext.h>

#include <GLES3/gl3.h>
#include <gtest/gtest.h>

#include <cstdlib>

using namespace loamap;

class EglContextGLTest : public test::GlTest {};

TEST_F(EglContextGLTest, CreatesEs3ContextAndReadsBackClearColor) {
    tools::Headless *h = target(8, 4);
    EXPECT_GE(h->context.glesMajor(), 3);
    std::printf("EGL platform %s, %s, %s\n", platform::eglPlatformName(h->context.platform()),
                h->context.versionString().c_str(), h->context.rendererString().c_str());
    h->context.bindTarget();
    glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    // Mark the top-left pixel green to check the row order of readRgba().
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 3, 1, 1); // GL's row 3 of 4 is the image's top row
    glClearColor(0.0f, 1.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    std::vector<std::uint8_t> px = h->context.readRgba();
    ASSERT_EQ(px.size(), 8u * 4u * 4u);
    EXPECT_EQ(px[0], 0);
    EXPECT_EQ(px[1], 255);
    EXPECT_EQ(px[4], 255); // the pixel right of it is red
    EXPECT_EQ(px[5], 0);
    const std::size_t last = px.size() - 4;
    EXPECT_EQ(px[last], 255);
    EXPECT_EQ(px[last + 3], 255);
}

TEST_F(EglContextGLTest, RejectsUnknownPlatformNameClearly) {
    EXPECT_FALSE(platform::parseEglPlatform("wayland").has_value());
    EXPECT_EQ(platform::parseEglPlatform("surfaceless"), platform::EglPlatform::Surfaceless);
}

TEST_F(EglContextGLTest, RejectsBadTargetSize) {
    tools::Headless *h = target(8, 8);
    auto r = h->context.resizeTarget(0, 10);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().code, ErrorCode::InvalidArgument);
    ASSERT_TRUE(h->context.resizeTarget(8, 8));
}
