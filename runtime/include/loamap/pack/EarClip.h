// SPDX-License-Identifier: MIT
// Ear clipping of one simple ring in integer coordinates: the cap triangulation that the
// LOAMAP_prisms decoder computes instead of reading it (kPrismEars). Exact int64 arithmetic,
// so the preprocessor, which checks the result before it sets the flag, and every runtime get
// the same triangles. Hand-written: Debian 12 packages no C++ polygon triangulator small
// enough for the runtime (mapbox/earcut.hpp is not packaged); CGAL stays in the preprocessor.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace loamap::pack {

using IntPoint = std::array<std::int64_t, 2>;

/** Rings above this many vertices are not ear-clipped (O(n^2)): their caps are stored. */
inline constexpr std::size_t kMaxEarClipVertices = 256;

/** Triangles (index triples into `ring`, counter-clockwise) of a counter-clockwise ring;
 *  a collinear vertex goes with a zero-area triangle. Empty when the ring is too large or
 *  clipping gets stuck (a self-intersecting ring). */
std::vector<std::uint32_t> earClip(std::span<const IntPoint> ring);

/** True when `triangles` triangulate the ring exactly: none clockwise, their edges sum to the
 *  ring's boundary and their areas to its area. The preprocessor's check before it trusts
 *  earClip for a ring. */
bool coversRing(std::span<const IntPoint> ring, std::span<const std::uint32_t> triangles);

} // namespace loamap::pack
