// SPDX-License-Identifier: MIT
// LOAMAP_STAGE_PEAKS (diag/RssPeaks.h): a stage's peak RSS is what it touched, not what came
// before.
#include "diag/RssPeaks.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>

using namespace loamap::prep;

#if defined(__SANITIZE_ADDRESS__)
#define LOAMAP_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define LOAMAP_ASAN 1
#endif
#endif

TEST(PeaksTest, AStageSeesWhatItTouchesAndTheNextOneDoesNot) {
#ifdef LOAMAP_ASAN
    GTEST_SKIP() << "AddressSanitizer holds freed memory in its quarantine";
#endif
    ASSERT_EQ(setenv("LOAMAP_STAGE_PEAKS", "1", 1), 0);
    if (!peaks::enabled()) {
        unsetenv("LOAMAP_STAGE_PEAKS");
        GTEST_SKIP() << "/proc/self/clear_refs is not writable here";
    }
    constexpr std::size_t kBytes = std::size_t(64) << 20;
    double touched = 0.0, idle = 0.0, outer = 0.0;
    {
        peaks::Scope all;
        {
            peaks::Scope stage;
            {
                const auto block = std::make_unique<char[]>(kBytes);
                volatile char *p = block.get();
                for (std::size_t i = 0; i < kBytes; i += 4096)
                    p[i] = char(i);
            }
            touched = stage.close();
        }
        {
            peaks::Scope stage;
            idle = stage.close();
        }
        outer = all.close();
    }
    EXPECT_GT(touched, 0.0);
    EXPECT_GE(touched, idle + 60.0) << "the 64 MiB block, freed before the second stage";
    EXPECT_GE(outer, touched) << "an enclosing stage holds its inner stages' peaks";
    EXPECT_GE(peaks::runMiB(), touched);
    unsetenv("LOAMAP_STAGE_PEAKS");
    EXPECT_FALSE(peaks::enabled());
    EXPECT_EQ(peaks::mark(), 0.0);
}
