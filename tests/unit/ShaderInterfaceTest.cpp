// SPDX-License-Identifier: MIT
// shaders_es/interface.h (C/GLSL common subset) and the C++ enums must agree.
#include "gl/Interface.h"

#include <interface.h>

#include <gtest/gtest.h>

TEST(ShaderInterfaceTest, AttributeLocationsMatch) {
    EXPECT_EQ(loamap::gl::kAttrPosition, LOAMAP_ATTR_POSITION);
    EXPECT_EQ(loamap::gl::kAttrNormal, LOAMAP_ATTR_NORMAL);
    EXPECT_EQ(loamap::gl::kAttrColor, LOAMAP_ATTR_COLOR);
    EXPECT_EQ(loamap::gl::kAttrFeature, LOAMAP_ATTR_FEATURE);
    EXPECT_EQ(loamap::gl::kAttrQuantized, LOAMAP_ATTR_QUANTIZED);
    EXPECT_EQ(loamap::gl::kAttrStepNormal, LOAMAP_ATTR_STEP_NORMAL);
}

TEST(ShaderInterfaceTest, UniformBlockBindingsMatch) {
    EXPECT_EQ(loamap::gl::kUboFrame, LOAMAP_UBO_FRAME);
    EXPECT_EQ(loamap::gl::kUboLandmarks, LOAMAP_UBO_LANDMARKS);
}
