// SPDX-License-Identifier: MIT
#include "RenderHarness.h"

#include <loamap/Geodesy.h>
#include <loamap/testing/RendererInspector.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace loamap::test {

namespace fs = std::filesystem;

void GlTest::SetUp() { ASSERT_NE(sharedHeadless(64, 64), nullptr) << "no GL context"; }

tools::Headless *GlTest::target(int width, int height) {
    tools::Headless *h = sharedHeadless(width, height);
    return h ? h : sharedHeadless(64, 64);
}

tools::Headless *sharedHeadless(int width, int height) {
    static tools::Headless *headless = []() -> tools::Headless * {
        auto h = tools::Headless::create(64, 64);
        if (!h) {
            ADD_FAILURE() << "no headless GL ES 3 context: " << h.error().describe();
            return nullptr;
        }
        return new tools::Headless(std::move(*h));
    }();
    if (!headless) return nullptr;
    if (headless->context.width() != width || headless->context.height() != height) {
        if (auto r = headless->context.resizeTarget(width, height); !r) {
            ADD_FAILURE() << r.error().describe();
            return nullptr;
        }
    }
    headless->renderer->clearMeshes();
    headless->renderer->setLight({});
    return headless;
}

namespace {

fs::path outputDir() {
    fs::path dir = LOAMAP_TEST_OUTPUT_DIR;
    fs::create_directories(dir);
    return dir;
}

} // namespace

std::vector<std::uint8_t> renderRgba(tools::Headless &headless, MapRenderer &map, int width,
                                     int height) {
    headless.context.bindTarget();
    loamap::testing::inspect(map).renderComplete(width, height);
    return headless.context.readRgba();
}

void saveOutput(const std::string &name, const tools::Image &image) {
    (void)tools::writePng((outputDir() / (name + ".png")).string(), image);
}

::testing::AssertionResult matchesGolden(const std::string &name, const tools::Image &actual,
                                         GoldenTolerance tolerance) {
    const fs::path golden = fs::path(LOAMAP_GOLDEN_DIR) / (name + ".png");
    const char *update = std::getenv("UPDATE_GOLDEN");
    if (update && std::string(update) == "1") {
        if (auto w = tools::writePng(golden.string(), actual); !w)
            return ::testing::AssertionFailure() << w.error().describe();
        std::printf("UPDATE_GOLDEN: wrote %s\n", golden.string().c_str());
        return ::testing::AssertionSuccess();
    }
    auto expected = tools::readPng(golden.string());
    const fs::path actualPath = outputDir() / (name + ".actual.png");
    if (!expected) {
        (void)tools::writePng(actualPath.string(), actual);
        return ::testing::AssertionFailure()
               << expected.error().describe() << " (actual written to " << actualPath
               << "; run with UPDATE_GOLDEN=1 to create the golden)";
    }
    if (expected->width != actual.width || expected->height != actual.height) {
        (void)tools::writePng(actualPath.string(), actual);
        return ::testing::AssertionFailure()
               << "size " << actual.width << "x" << actual.height << " differs from golden "
               << expected->width << "x" << expected->height;
    }
    tools::Image diff = actual;
    int differing = 0;
    int worst = 0;
    for (int y = 0; y < actual.height; ++y) {
        for (int x = 0; x < actual.width; ++x) {
            const std::uint8_t *a = actual.pixel(x, y);
            const std::uint8_t *e = expected->pixel(x, y);
            int d = 0;
            for (int c = 0; c < 4; ++c)
                d = std::max(d, std::abs(int(a[c]) - int(e[c])));
            worst = std::max(worst, d);
            std::uint8_t *out =
                diff.rgba.data() + (static_cast<std::size_t>(y) * actual.width + x) * 4;
            if (d > tolerance.perChannel) {
                ++differing;
                out[0] = 255, out[1] = 0, out[2] = 0, out[3] = 255;
            } else {
                // Faded copy of the actual image, so the red marks have context.
                for (int c = 0; c < 3; ++c)
                    out[c] = static_cast<std::uint8_t>(128 + a[c] / 2);
                out[3] = 255;
            }
        }
    }
    if (differing > tolerance.maxDifferingPixels) {
        const fs::path diffPath = outputDir() / (name + ".diff.png");
        (void)tools::writePng(actualPath.string(), actual);
        (void)tools::writePng(diffPath.string(), diff);
        return ::testing::AssertionFailure()
               << name << ": " << differing << " pixels differ by more than "
               << tolerance.perChannel << " (allowed " << tolerance.maxDifferingPixels << ", worst "
               << worst << "); see " << actualPath << " and " << diffPath;
    }
    return ::testing::AssertionSuccess();
}

glm::dvec2 latLonOf(const pack::Origin &o, glm::dvec2 p) {
    glm::dvec2 ll(o.latDeg, o.lonDeg);
    for (int k = 0; k < 4; ++k) {
        const glm::dvec3 e = geodeticToEnu(o.latDeg, o.lonDeg, o.heightM, ll.x, ll.y, o.heightM);
        ll += glm::dvec2((p.y - e.y) / 111320.0,
                         (p.x - e.x) / (111320.0 * std::cos(glm::radians(ll.x))));
    }
    return ll;
}

} // namespace loamap::test
