// SPDX-License-Identifier: MIT
// shaders_es/interface.h (C/GLSL common subset) is the one spelling of the vocabulary that
// GLSL needs; every constant there equals its C++ twin, and no shader spells its own.
#include "gl/Interface.h"
#include "gl/UniformBlocks.h"
#include "terrain/LensMask.h"

#include <loamap/MapOptions.h>
#include <loamap/Names.h>
#include <loamap/pack/Format.h>

#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <interface.h>
#include <sstream>

using namespace loamap;

TEST(ShaderInterfaceTest, AttributeLocationsAndBindingsMatch) {
    EXPECT_EQ(gl::kAttrPosition, LOAMAP_ATTR_POSITION);
    EXPECT_EQ(gl::kAttrNormal, LOAMAP_ATTR_NORMAL);
    EXPECT_EQ(gl::kAttrColor, LOAMAP_ATTR_COLOR);
    EXPECT_EQ(gl::kAttrFeature, LOAMAP_ATTR_FEATURE);
    EXPECT_EQ(gl::kAttrQuantized, LOAMAP_ATTR_QUANTIZED);
    EXPECT_EQ(gl::kAttrStepNormal, LOAMAP_ATTR_STEP_NORMAL);
    EXPECT_EQ(gl::kUboFrame, LOAMAP_UBO_FRAME);
    EXPECT_EQ(gl::kUboLandmarks, LOAMAP_UBO_LANDMARKS);
    EXPECT_EQ(gl::kUboLoa, LOAMAP_UBO_LOA);
    EXPECT_EQ(gl::kUboBend, LOAMAP_UBO_BEND);
    // Every block has its own binding point.
    for (std::size_t i = 0; i < std::size(gl::kBlocks); ++i)
        for (std::size_t j = i + 1; j < std::size(gl::kBlocks); ++j)
            EXPECT_NE(gl::kBlocks[i].binding, gl::kBlocks[j].binding);
}

TEST(ShaderInterfaceTest, FeatureKindsAndStyleClassesMatchThePackFormat) {
    using K = pack::FeatureKind;
    EXPECT_EQ(int(K::Building), LOAMAP_KIND_BUILDING);
    EXPECT_EQ(int(K::Block), LOAMAP_KIND_BLOCK);
    EXPECT_EQ(int(K::Landmark), LOAMAP_KIND_LANDMARK);
    EXPECT_EQ(int(K::Road), LOAMAP_KIND_ROAD);
    EXPECT_EQ(int(K::Water), LOAMAP_KIND_WATER);
    EXPECT_EQ(int(K::Green), LOAMAP_KIND_GREEN);
    EXPECT_EQ(int(K::Wood), LOAMAP_KIND_WOOD);
    EXPECT_EQ(int(K::Terrain), LOAMAP_KIND_TERRAIN);
    EXPECT_EQ(int(K::Ground), LOAMAP_KIND_GROUND);
    EXPECT_EQ(int(pack::kFeatureKindCount), LOAMAP_KIND_COUNT);
    EXPECT_EQ(int(pack::kRoadOutlineStyle), LOAMAP_ROAD_OUTLINE_STYLE);
    EXPECT_EQ(MapStyle{}.kindColours.size(), std::size_t(LOAMAP_KIND_COUNT));
    EXPECT_EQ(MapStyle{}.roadColours.size(), std::size_t(LOAMAP_ROAD_CLASS_COUNT));
    EXPECT_LE(LOAMAP_ROAD_CLASS_COUNT, LOAMAP_ROAD_OUTLINE_STYLE);
    // The feature texture packs kind and LOAs into one float: they must not overlap.
    EXPECT_GE(LOAMAP_PACK_LOA, LOAMAP_KIND_COUNT);
    EXPECT_GE(LOAMAP_PACK_LAST_LOA / LOAMAP_PACK_LOA, int(pack::kMaxLoas));
}

TEST(ShaderInterfaceTest, ModesAndLimitsMatchTheCppEnums) {
    EXPECT_EQ(int(TransitionMode::Alpha), LOAMAP_LOA_TRANSITION_ALPHA);
    EXPECT_EQ(int(TransitionMode::Vertical), LOAMAP_LOA_TRANSITION_VERTICAL);
    EXPECT_EQ(int(TerrainStyle::Shaded), LOAMAP_TERRAIN_SHADED);
    EXPECT_EQ(int(TerrainStyle::Hypsometric), LOAMAP_TERRAIN_HYPSOMETRIC);
    EXPECT_EQ(int(TerrainStyle::Tinted), LOAMAP_TERRAIN_TINTED);
    EXPECT_EQ(int(TerrainStyle::Tanaka), LOAMAP_TERRAIN_TANAKA);
    EXPECT_EQ(int(GammaMode::Global), LOAMAP_GAMMA_GLOBAL);
    EXPECT_EQ(int(GammaMode::Distance), LOAMAP_GAMMA_DISTANCE);
    EXPECT_EQ(int(GammaMode::Lens), LOAMAP_GAMMA_LENS);
    EXPECT_EQ(MapStyle{}.terrainRamp.size(), std::size_t(LOAMAP_TERRAIN_RAMP_SIZE));
    EXPECT_EQ(int(pack::kMaxLoas), LOAMAP_MAX_LOAS);
    EXPECT_EQ(sizeof(gl::LandmarkBlock::centre) / sizeof(gl::LandmarkBlock::centre[0]),
              std::size_t(LOAMAP_MAX_LANDMARKS));
    EXPECT_EQ(int(pack::kMaxFeatures), 1 << LOAMAP_ID_BITS);
    // Every enum value has a name and the names parse back.
    for (auto [e, n] : NameTable<TerrainStyle>::kNames)
        EXPECT_EQ(parseName<TerrainStyle>(n), e);
    for (auto [e, n] : NameTable<ViewMode>::kNames)
        EXPECT_EQ(parseName<ViewMode>(n), e);
    EXPECT_EQ(nameList<GammaMode>(), "global, distance or lens");
    EXPECT_FALSE(parseName<TransitionMode>("sideways"));
}

// No shader defines a LOAMAP_ constant of its own (include guards aside), and no shader
// compares a kind, style or mode with a bare number. (Plain string scanning: std::regex trips
// GCC 12's -Wmaybe-uninitialized under the sanitizer flags.)
TEST(ShaderInterfaceTest, NoShaderSpellsItsOwnVocabulary) {
    const std::filesystem::path dir = LOAMAP_SHADER_DIR;
    int files = 0;
    for (const auto &e : std::filesystem::recursive_directory_iterator(dir)) {
        const auto ext = e.path().extension();
        if (ext != ".vert" && ext != ".frag" && ext != ".glsl") continue;
        ++files;
        std::ifstream in(e.path());
        std::string line;
        while (std::getline(in, line)) {
            std::istringstream words(line);
            std::string first, name;
            words >> first >> name;
            if (first == "#define" && name.starts_with("LOAMAP_")) {
                EXPECT_TRUE(name.ends_with("_GLSL")) << e.path() << " defines " << name;
            }
            for (const char *subject :
                 {"kind", "styleClass", "u_terrainStyle", "u_gammaMode", "u_transition"}) {
                for (std::size_t at = line.find(subject); at != std::string::npos;
                     at = line.find(subject, at + 1)) {
                    std::size_t k = at + std::string_view(subject).size();
                    while (k < line.size() && line[k] == ' ')
                        ++k;
                    if (line.compare(k, 2, "==") != 0) continue;
                    k += 2;
                    while (k < line.size() && line[k] == ' ')
                        ++k;
                    EXPECT_FALSE(k < line.size() &&
                                 std::isdigit(static_cast<unsigned char>(line[k])))
                        << e.path() << " compares " << subject << " with a bare number: " << line;
                }
            }
        }
    }
    EXPECT_GT(files, 10);
}
