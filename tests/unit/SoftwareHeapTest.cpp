// SPDX-License-Identifier: MIT
// The heap kept under a software rasterizer (platform/SoftwareHeap.h): which renderers count,
// the environment's way out, and on glibc that a frame's freed memory stays in the process, so
// the next frame faults no page in (glibc's own threshold hands it back to the kernel).
#include <loamap/platform/SoftwareHeap.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <vector>

#if defined(__GLIBC__)
#include <malloc.h>
#include <sys/resource.h>
#endif

using namespace loamap::platform;

TEST(SoftwareHeapTest, SoftwareRasterizersAreKnownByTheirRendererString) {
    EXPECT_TRUE(isSoftwareRasterizer("llvmpipe (LLVM 15.0.6, 256 bits)"));
    EXPECT_TRUE(isSoftwareRasterizer("softpipe"));
    EXPECT_TRUE(isSoftwareRasterizer("ANGLE (Google, Vulkan 1.3.0 (SwiftShader Device))"));
    EXPECT_FALSE(isSoftwareRasterizer("Mali-G78"));
    EXPECT_FALSE(isSoftwareRasterizer("NVIDIA H100/PCIe/SSE2"));
    EXPECT_FALSE(keepHeapForSoftwareGl("Adreno (TM) 740")); // a GPU: nothing changes
}

TEST(SoftwareHeapTest, TheEnvironmentKeepsGlibcsOwnTrim) {
    setenv("LOAMAP_HEAP_TRIM", "default", 1);
    EXPECT_FALSE(keepHeapForSoftwareGl("llvmpipe (LLVM 15.0.6, 256 bits)"));
    unsetenv("LOAMAP_HEAP_TRIM");
}

#if defined(__GLIBC__)
namespace {
// The page faults of one frame's worth of 64 KiB blocks (below the mmap threshold: in the
// heap), each touched, then freed.
long faultsOfAFrame() {
    rusage before{}, after{};
    getrusage(RUSAGE_SELF, &before);
    std::vector<char *> blocks;
    for (int i = 0; i < 256; ++i) { // 16 MiB
        blocks.push_back(static_cast<char *>(std::malloc(64 << 10)));
        std::memset(blocks.back(), i, 64 << 10);
    }
    for (auto it = blocks.rbegin(); it != blocks.rend(); ++it)
        std::free(*it);
    getrusage(RUSAGE_SELF, &after);
    return after.ru_minflt - before.ru_minflt;
}
} // namespace

TEST(SoftwareHeapTest, OnGlibcTheNextFrameFaultsNoPageIn) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
    GTEST_SKIP() << "a sanitizer's allocator stands in for glibc's heap";
#endif
    long trimmed = 0, kept = 0;
    // glibc's default threshold (128 KiB), whatever an earlier test in this process set (one
    // that made an EGL context on llvmpipe raised it).
    ASSERT_EQ(mallopt(M_TRIM_THRESHOLD, 128 * 1024), 1);
    for (int i = 0; i < 3; ++i) // glibc's own threshold: the top of the heap handed back
        trimmed = faultsOfAFrame();
    ASSERT_TRUE(keepHeapForSoftwareGl("llvmpipe (LLVM 15.0.6, 256 bits)"));
    for (int i = 0; i < 3; ++i)
        kept = faultsOfAFrame();
    EXPECT_GT(trimmed, 1000) << "16 MiB is 4,096 pages";
    EXPECT_LT(kept, 100);
}
#endif
