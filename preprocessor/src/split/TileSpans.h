// SPDX-License-Identifier: MIT
// The tiles of a span across the ranks of a split (tiles/tiles.cpp tiles them): rank 0 plans
// them from every item, each tile is encoded by the rank that made most of its triangles, the
// others send it their items' geometry, and the encoded bytes go to rank 0, which writes the
// pack. In one process the plan is the quadtree's leaves with every item at hand, and nothing
// travels.
#pragma once

#include "features/scene.h"
#include "split/Split.h"

#include <array>
#include <cstdint>
#include <functional>
#include <unordered_map>
#include <vector>

namespace loamap::prep {

/** A leaf of a span's quadtree: its place, its box and its items (into the span's items). */
struct TileNode {
    std::uint32_t level, x, y;
    std::array<double, 4> b;
    std::vector<std::uint32_t> items;
};

/** A tile as every rank knows it: its place, the union of its items' bounds, and the rank that
 *  encodes it. */
struct Tile {
    std::uint32_t level = 0, x = 0, y = 0;
    std::array<float, 6> boundsM{};
    std::int32_t encoder = 0;
};
// An item of a tile, on the rank that encodes it: one of its own (`local`, into the span's
// items) or one whose maker sends it (by feature id: an item's own).
struct Member {
    static constexpr std::uint32_t kBorrowed = 0xFFFFFFFFu;
    std::uint32_t local = kBorrowed;
    std::uint32_t featureId = 0;
    std::int32_t maker = 0;
};
// What this rank does in a span's tiling: every tile, the members of those it encodes, and
// where its own items in the others' tiles go (local index, encoder).
struct SpanPlan {
    std::vector<Tile> tiles;
    std::vector<std::vector<Member>> members; ///< per tile; empty where another rank encodes it
    std::vector<std::pair<std::uint32_t, std::int32_t>> sends;
};

/** Rank 0 holds every item of the span (the others' as summaries) and plans the tiles from the
 *  quadtree's leaves (`planLeaves`, called there only): each is encoded by the rank that made
 *  most of its triangles (ties: the lower rank), the others send it the geometry of their items
 *  in it. Every rank gets the tiles and what concerns it (one allToAll): the members of its
 *  tiles, and where its items go. A rank other than 0 holds only the items it made, in feature
 *  id order; an item it does not hold is named to it by id. Collective. */
SpanPlan planSpan(const std::vector<const ItemMesh *> &items,
                  const std::function<std::vector<TileNode>()> &planLeaves, const Split &split);

/** The geometry of the items of this rank's tiles that other ranks made, by feature id; this
 *  rank's own items in the others' tiles are sent (and released, where `owned` is given).
 *  Collective; throws std::runtime_error when an item does not arrive or does not decode. */
std::unordered_map<std::uint32_t, ItemMesh>
borrowTileItems(const std::vector<const ItemMesh *> &items, const std::vector<ItemMesh *> *owned,
                SpanPlan &plan, const Split &split);

/** The tiles' bytes from the ranks that encoded them (tile k by rank `encoder[k]`, which holds
 *  blobs[k]) to rank 0, which writes the pack; the other ranks are left without them: on every
 *  rank they would be the whole pack again. Collective (nothing to do in one process); on rank
 *  0 throws std::runtime_error when a tile does not arrive, or arrives empty or from another
 *  rank. */
void gatherTilesToWriter(std::vector<std::vector<std::uint8_t>> &blobs,
                         const std::vector<int> &encoder, const Split &split);

} // namespace loamap::prep
