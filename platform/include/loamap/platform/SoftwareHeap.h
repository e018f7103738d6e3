// SPDX-License-Identifier: MIT
// The process heap under a software rasterizer. Mesa's llvmpipe allocates its scene's bins
// and vertex buffers anew for every frame and frees them at its end; glibc then hands the top
// of the heap back to the kernel (its trim threshold adapts to about twice the largest block,
// far below a frame's few MiB), and the next frame faults every page in again: about 3,000
// page faults a frame for the 23k-building city at 3.3 km, a third of the frame. Keeping up to
// kSoftwareHeapKeepBytes of free heap ends the churn; the heap stays as large as a frame needs.
#pragma once

#include <cstddef>
#include <string_view>

namespace loamap::platform {

inline constexpr std::size_t kSoftwareHeapKeepBytes = std::size_t(64) << 20;

/** Whether `glRenderer` (GL_RENDERER) names a software rasterizer: llvmpipe, softpipe,
 *  SwiftShader. */
bool isSoftwareRasterizer(std::string_view glRenderer);

/**
 * On glibc, with a software rasterizer, raises the heap's trim threshold to
 * kSoftwareHeapKeepBytes (`mallopt(M_TRIM_THRESHOLD)`, process-wide) unless the environment
 * says `LOAMAP_HEAP_TRIM=default`; returns whether it did. EglContext and SdlWindow call it
 * once their context is current; an app with its own context may call it too.
 */
bool keepHeapForSoftwareGl(std::string_view glRenderer);

} // namespace loamap::platform
