// SPDX-License-Identifier: MIT
#include <loamap/Check.h>

#include <gtest/gtest.h>

namespace {

int evaluations = 0;
bool counted(bool value) {
    ++evaluations;
    return value;
}

TEST(CheckTest, PassingChecksDoNothing) {
    evaluations = 0;
    LOAMAP_CHECK(counted(true), "never printed");
    EXPECT_EQ(evaluations, 1);
}

TEST(CheckTest, AFailedCheckNamesTheConditionTheMessageAndThePlace) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    EXPECT_DEATH(LOAMAP_CHECK(1 + 1 == 3, "arithmetic broke"),
                 "CheckTest\\.cpp:[0-9]+: check failed: 1 \\+ 1 == 3: arithmetic broke");
}

TEST(CheckTest, AssertsAreCompiledOutInRelease) {
    evaluations = 0;
#ifdef NDEBUG
    LOAMAP_ASSERT(counted(false), "not evaluated");
    EXPECT_EQ(evaluations, 0);
#else
    EXPECT_DEATH(LOAMAP_ASSERT(counted(false), "debug assert"), "debug assert");
    LOAMAP_ASSERT(counted(true), "evaluated");
    EXPECT_EQ(evaluations, 1);
#endif
}

} // namespace
