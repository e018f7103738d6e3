// SPDX-License-Identifier: MIT
// loamap::parallelFor: every index once, any thread count, the first exception carried back.
#include <loamap/Parallel.h>

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

using loamap::parallelFor;

TEST(ParallelTest, EveryIndexRunsOnceForAnyThreadCount) {
    for (int threads : {0, 1, 2, 3, 8, 64}) {
        for (std::size_t n : {std::size_t(0), std::size_t(1), std::size_t(7), std::size_t(1000)}) {
            std::vector<std::atomic<int>> hits(n);
            parallelFor(n, threads, [&](std::size_t i) { hits[i]++; });
            for (std::size_t i = 0; i < n; ++i)
                ASSERT_EQ(hits[i].load(), 1) << "n " << n << " threads " << threads;
        }
    }
    // Per-index slots give the same result whatever the thread count.
    auto squares = [](int threads) {
        std::vector<long> out(500);
        parallelFor(out.size(), threads, [&](std::size_t i) { out[i] = long(i * i); });
        return out;
    };
    EXPECT_EQ(squares(1), squares(7));
}

TEST(ParallelTest, TheFirstExceptionReachesTheCallerAndStopsTheRest) {
    for (int threads : {1, 4}) {
        std::atomic<int> ran{0};
        std::atomic<bool> thrown{false};
        try {
            // Later items wait for the throw and then take a millisecond each, so the other
            // workers cannot drain all 10000 indices while the failing one unwinds (they did
            // on a loaded CI machine when every item was free).
            parallelFor(10000, threads, [&](std::size_t i) {
                ran++;
                if (i == 10) {
                    thrown = true;
                    throw std::runtime_error("item 10 failed");
                }
                if (i < 10) return;
                while (!thrown)
                    std::this_thread::yield();
                std::this_thread::sleep_for(std::chrono::milliseconds(1));
            });
            FAIL() << "no exception";
        } catch (const std::runtime_error &e) {
            EXPECT_STREQ(e.what(), "item 10 failed");
        }
        EXPECT_LT(ran.load(), 10000) << "the remaining indices are skipped";
    }
    EXPECT_GE(loamap::resolveThreads(0), 1);
    EXPECT_EQ(loamap::resolveThreads(3), 3);
}
