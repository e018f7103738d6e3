// SPDX-License-Identifier: MIT
// Render-test harness: one shared headless context per test binary and golden comparison.
#pragma once

#include "common/Headless.h"

#include <loamap/MapRenderer.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

namespace loamap::test {

/**
 * The process-wide headless context + renderer (created on first use, never destroyed:
 * tearing EGL down from a static destructor races Mesa's own atexit handlers).
 * Fails the calling test when no context can be made.
 */
tools::Headless *sharedHeadless(int width, int height);

/**
 * Base fixture of every GL test: SetUp fails the test (and skips its body) when no headless
 * context can be made; target(w, h) sizes the shared context's target and returns it (never
 * null once SetUp passed; a failed resize is reported as a failure).
 */
class GlTest : public ::testing::Test {
  protected:
    void SetUp() override;
    tools::Headless *target(int width, int height);
};

struct GoldenTolerance {
    /** Largest |actual - golden| per channel that still counts as equal. */
    int perChannel = 0;
    /** How many pixels may exceed perChannel before the test fails. */
    int maxDifferingPixels = 0;
};

/**
 * Compares `actual` to tests/golden/<name>.png. With UPDATE_GOLDEN=1 in the environment the
 * golden is (re)written instead and the check passes. On failure writes
 * <build>/test-output/<name>.actual.png and <name>.diff.png (differing pixels in red).
 */
::testing::AssertionResult matchesGolden(const std::string &name, const tools::Image &actual,
                                         GoldenTolerance tolerance);

/** Binds `headless`'s target, renders `map`'s complete frame into it (the inspector's
 *  renderComplete) and reads it back (RGBA, as EglContext::readRgba gives it). */
std::vector<std::uint8_t> renderRgba(tools::Headless &headless, MapRenderer &map, int width,
                                     int height);

/** Local metres of `origin`'s frame back to degrees (latitude, longitude): Newton on
 *  geodeticToEnu from the plain scale, to well under a millimetre within a city. */
glm::dvec2 latLonOf(const pack::Origin &origin, glm::dvec2 enuM);

/** Writes `image` to <build>/test-output/<name>.png (for looking at, not compared). */
void saveOutput(const std::string &name, const tools::Image &image);

} // namespace loamap::test
