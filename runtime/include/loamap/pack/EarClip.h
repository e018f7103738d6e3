// SPDX-License-Identifier: MIT
// Ear clipping of a polygon in integer coordinates, its holes first joined to the outer ring by
// bridges: the cap triangulation that the LOAMAP_prisms decoder computes instead of reading it
// (kPrismEars). Exact int64 arithmetic,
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

/** Polygons above this many vertices are not ear-clipped (O(n^2)): their caps are stored. */
inline constexpr std::size_t kMaxEarClipVertices = 4096;

/** Triangles (index triples into `ring`, counter-clockwise) of a counter-clockwise ring;
 *  a collinear vertex goes with a zero-area triangle. Empty when the ring is too large or
 *  clipping gets stuck (a self-intersecting ring). */
std::vector<std::uint32_t> earClip(std::span<const IntPoint> ring);

/** Triangles (index triples into `points`, counter-clockwise) of a polygon whose rings are
 *  consecutive runs of `points` of the lengths `counts`: the outer ring counter-clockwise, then
 *  the holes clockwise. Each hole, the one reaching furthest east first, is joined to what is
 *  joined so far by a bridge from its easternmost vertex to the nearest vertex it sees; then
 *  earClip of the one ring that makes. One ring: earClip. Empty when the polygon is too large,
 *  a hole sees nothing or clipping gets stuck. */
std::vector<std::uint32_t> earClipPolygon(std::span<const IntPoint> points,
                                          std::span<const std::uint32_t> counts);

/** True when `triangles` triangulate the polygon exactly: none clockwise, their edges sum to
 *  the rings' boundaries and their areas to its area (holes count negative). */
bool coversPolygon(std::span<const IntPoint> points, std::span<const std::uint32_t> counts,
                   std::span<const std::uint32_t> triangles);

/** True when `triangles` triangulate the ring exactly: none clockwise, their edges sum to the
 *  ring's boundary and their areas to its area. The preprocessor's check before it trusts
 *  earClip for a ring. */
bool coversRing(std::span<const IntPoint> ring, std::span<const std::uint32_t> triangles);

} // namespace loamap::pack
