// SPDX-License-Identifier: MIT
// The end of a frame as a tool handles it (loamap-view): the window's framebuffer bound, GL
// waited for (frame timing), the bound framebuffer read back (window shots). Through the
// runtime's gl/ helpers, so that no tool calls GL itself. Part of loamap_testing.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

namespace loamap::testing {

/** Binds the window's framebuffer (the default one, 0). */
void bindWindowFramebuffer();

/** Waits until every GL command issued has finished. */
void finishGl();

/** The bound framebuffer's `width` x `height` RGBA8 pixels, rows top-down. */
std::vector<std::uint8_t> readBoundTopDown(int width, int height);

/** Runs `drop` with every GL object that dies in it forgetting its name without calling GL:
 *  the objects of a context that is gone (a tool replacing its context, the context-loss
 *  soak). */
void withContextGone(const std::function<void()> &drop);

} // namespace loamap::testing
