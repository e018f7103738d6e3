// SPDX-License-Identifier: MIT
// Midpoint subdivision of a triangle list, shared by the wood canopies (pack/WoodCanopy.cpp)
// and the preprocessor's draping of flat features on terrain (terrain/terrain.cpp).
#pragma once

#include <cstdint>
#include <vector>

namespace loamap::pack {

/**
 * One pass over the triangles `tris` (indices, three per triangle): every edge (a, b) for which
 * `isLong(a, b)` holds is split at vertex `mid(a, b)`, which the caller makes once per edge so
 * that neighbours share it (no cracks). A triangle with one long edge becomes two, with three
 * long edges four; with two long edges (a, b) and (b, d) it becomes the corner (ab, b, bc) and
 * the quad a, ab, bc, d, cut along ab-d where `cutAbToD(a, ab, bc, d)` says so, else along
 * a-bc. Winding is kept. Returns whether any edge was split.
 */
template <typename IsLong, typename Mid, typename CutAbToD>
bool splitLongEdgesOnce(std::vector<std::uint32_t> &tris, IsLong &&isLong, Mid &&mid,
                        CutAbToD &&cutAbToD) {
    std::vector<std::uint32_t> next;
    next.reserve(tris.size() * 2);
    bool split = false;
    for (std::size_t t = 0; t + 2 < tris.size(); t += 3) {
        const std::uint32_t c[3] = {tris[t], tris[t + 1], tris[t + 2]};
        const bool l[3] = {isLong(c[0], c[1]), isLong(c[1], c[2]), isLong(c[2], c[0])};
        const int n = int(l[0]) + int(l[1]) + int(l[2]);
        split = split || n > 0;
        if (n == 0) {
            next.insert(next.end(), c, c + 3);
            continue;
        }
        if (n == 3) {
            const std::uint32_t ab = mid(c[0], c[1]), bc = mid(c[1], c[2]), ca = mid(c[2], c[0]);
            next.insert(next.end(), {c[0], ab, ca, ab, c[1], bc, ca, bc, c[2], ab, bc, ca});
            continue;
        }
        // Rotated so that edge (a, b) is split, and for two splits also (b, d).
        const int r = n == 1 ? (l[0] ? 0 : l[1] ? 1 : 2) : (!l[2] ? 0 : !l[0] ? 1 : 2);
        const std::uint32_t a = c[r], b = c[(r + 1) % 3], d = c[(r + 2) % 3];
        const std::uint32_t ab = mid(a, b);
        if (n == 1) {
            next.insert(next.end(), {a, ab, d, ab, b, d});
            continue;
        }
        const std::uint32_t bc = mid(b, d);
        next.insert(next.end(), {ab, b, bc});
        if (cutAbToD(a, ab, bc, d))
            next.insert(next.end(), {a, ab, d, ab, bc, d});
        else
            next.insert(next.end(), {a, ab, bc, a, bc, d});
    }
    tris.swap(next);
    return split;
}

} // namespace loamap::pack
