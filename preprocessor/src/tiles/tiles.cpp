// SPDX-License-Identifier: MIT
#include "tiles/tiles.h"

#include "generalize/loascale.h"
#include "split/SceneWire.h"
#include "split/Split.h"
#include "tiles/codec/MeshEncoders.h"

#include <loamap/Parallel.h>

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <unordered_map>

namespace loamap::prep {

Result<std::vector<std::uint8_t>> encodeGlb(const std::vector<const ItemMesh *> &items,
                                            int quantizationBits, std::uint32_t &triangleCount,
                                            std::string_view codec) {
    auto encoder = meshEncoder(codec);
    if (!encoder) return tl::unexpected(encoder.error());
    auto mesh = (*encoder)->encode(mergeItems(items), quantizationBits);
    if (!mesh) return tl::unexpected(mesh.error());
    triangleCount = mesh->triangles;
    return writeTileGlb(*mesh);
}

namespace {

struct Node {
    std::uint32_t level, x, y;
    std::array<double, 4> b;
    std::vector<std::uint32_t> items;
};

// Whether a tile encoded (or why not) and its triangles, as it travels to every rank; its
// bytes travel to rank 0 only (gatherTilesToWriter).
struct Encoded {
    bool ok = false;
    Error error;
    std::uint32_t tris = 0;
};
void write(wire::Writer &w, const Encoded &e) {
    w.pod(std::uint8_t(e.ok)), wire::write(w, e.error), w.pod(e.tris);
}
bool read(wire::Reader &r, Encoded &e) {
    std::uint8_t ok = 0;
    const bool good = r.pod(ok) && wire::read(r, e.error) && r.pod(e.tris);
    e.ok = ok != 0;
    return good;
}

} // namespace

namespace {

// An item's geometry is released (ItemMesh::release) once it is in its tile: nothing reads it
// after that (every item lies in one tile of one span), and on a split the last tiles would
// otherwise be encoded on top of every mesh of the city and its travelling copies.

Result<void> tileSpanImpl(const std::vector<const ItemMesh *> &itemPtrs,
                          const std::vector<ItemMesh *> *owned, std::uint32_t loa,
                          std::uint32_t lastLoa, const std::array<double, 4> &boundsM,
                          const Settings &s, TileSet &out, double planQuantumM, const Split &split);

} // namespace

Result<void> tileSpan(const std::vector<const ItemMesh *> &itemPtrs, std::uint32_t loa,
                      std::uint32_t lastLoa, const std::array<double, 4> &boundsM,
                      const Settings &s, TileSet &out, double planQuantumM) {
    return tileSpanImpl(itemPtrs, nullptr, loa, lastLoa, boundsM, s, out, planQuantumM,
                        Split::local());
}

Result<void> tileSpan(const std::vector<ItemMesh *> &itemPtrs, std::uint32_t loa,
                      std::uint32_t lastLoa, const std::array<double, 4> &boundsM,
                      const Settings &s, TileSet &out, double planQuantumM, const Split &split) {
    const std::vector<const ItemMesh *> view(itemPtrs.begin(), itemPtrs.end());
    return tileSpanImpl(view, &itemPtrs, loa, lastLoa, boundsM, s, out, planQuantumM, split);
}

void gatherTilesToWriter(std::vector<std::vector<std::uint8_t>> &blobs,
                         const std::vector<int> &encoder, const Split &split) {
    std::vector<std::vector<std::uint8_t>> perRank(std::size_t(split.size()));
    if (split.rank() != 0) {
        wire::Writer w;
        std::size_t total = 0; // reserved: growth by doubling would hold up to twice the bytes
        for (std::size_t k = 0; k < blobs.size(); ++k)
            if (encoder[k] == split.rank()) total += 2 * sizeof(std::uint64_t) + blobs[k].size();
        w.bytes().reserve(total);
        for (std::size_t k = 0; k < blobs.size(); ++k)
            if (encoder[k] == split.rank()) {
                w.pod(std::uint64_t(k)), w.pods(blobs[k]);
                std::vector<std::uint8_t>().swap(blobs[k]); // it travels as bytes now
            }
        perRank[0] = std::move(w.bytes());
    }
    auto incoming = split.allToAll(std::move(perRank));
    if (split.rank() != 0) return;
    std::size_t arrived = 0, expected = 0;
    for (std::size_t k = 0; k < blobs.size(); ++k)
        expected += encoder[k] != 0 ? 1 : 0;
    for (std::size_t r = 1; r < incoming.size(); ++r) {
        wire::Reader rd(incoming[r]);
        while (rd.ok() && !rd.done()) {
            std::uint64_t k = blobs.size();
            if (!rd.pod(k) || k >= blobs.size() || encoder[k] != int(r) || !blobs[k].empty() ||
                !rd.pods(blobs[k]) || blobs[k].empty())
                throw std::runtime_error("rank " + std::to_string(r) +
                                         " sent tile bytes that do not decode");
            ++arrived;
        }
        std::vector<std::uint8_t>().swap(incoming[r]); // decoded: the bytes are spare
    }
    if (arrived != expected)
        throw std::runtime_error("rank 0 received " + std::to_string(arrived) + " of " +
                                 std::to_string(expected) + " tiles from the other ranks");
}

namespace {

// The quadtree by item centre: each item lives in exactly one leaf (no splitting of meshes),
// so a tile's bounds are the union of its items' bounds. Leaves in (level, y, x) order.
std::vector<Node> planLeaves(const std::vector<const ItemMesh *> &items,
                             const std::array<double, 4> &boundsM, std::size_t maxTriangles) {
    std::vector<Node> leaves;
    std::vector<Node> stack;
    Node root{0, 0, 0, boundsM, {}};
    for (std::uint32_t i = 0; i < items.size(); ++i)
        root.items.push_back(i);
    stack.push_back(std::move(root));
    while (!stack.empty()) {
        Node n = std::move(stack.back());
        stack.pop_back();
        std::size_t tris = 0;
        for (auto i : n.items)
            tris += items[i]->triangleCount();
        if (tris <= maxTriangles || n.items.size() <= 1 || n.level >= 12) {
            if (!n.items.empty()) leaves.push_back(std::move(n));
            continue;
        }
        const double mx = 0.5 * (n.b[0] + n.b[2]), my = 0.5 * (n.b[1] + n.b[3]);
        Node kids[4];
        for (int q = 0; q < 4; ++q) {
            const int qx = q & 1, qy = q >> 1;
            kids[q] = Node{n.level + 1,
                           n.x * 2 + qx,
                           n.y * 2 + qy,
                           {qx ? mx : n.b[0], qy ? my : n.b[1], qx ? n.b[2] : mx, qy ? n.b[3] : my},
                           {}};
        }
        for (auto i : n.items) {
            const auto &ib = items[i]->boundsM;
            const double cx = 0.5 * (ib[0] + ib[3]), cy = 0.5 * (ib[1] + ib[4]);
            kids[(cx >= mx ? 1 : 0) | (cy >= my ? 2 : 0)].items.push_back(i);
        }
        for (int q = 3; q >= 0; --q)
            stack.push_back(std::move(kids[q]));
    }
    std::sort(leaves.begin(), leaves.end(), [](const Node &a, const Node &b) {
        return std::tie(a.level, a.y, a.x) < std::tie(b.level, b.y, b.x);
    });
    return leaves;
}

// A tile as every rank knows it: its place, the union of its items' bounds, and the rank that
// encodes it.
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

// Rank 0 holds every item of the span (the others' as summaries) and plans the tiles: each is
// encoded by the rank that made most of its triangles (ties: the lower rank), the others send
// it the geometry of their items in it. Every rank gets the tiles and what concerns it (one
// allToAll): the members of its tiles, and where its items go. A rank other than 0 holds only
// the items it made, in feature id order; an item it does not hold is named to it by id.
SpanPlan planSpan(const std::vector<const ItemMesh *> &items, const std::array<double, 4> &boundsM,
                  std::size_t maxTriangles, const Split &split) {
    SpanPlan plan;
    const int me = split.rank();
    const auto maker = [&](std::uint32_t i) {
        return items[i]->isRemote() ? int(items[i]->remote.rank) : me;
    };
    std::vector<std::vector<std::uint8_t>> perRank(std::size_t(split.size()));
    if (me == 0) {
        const std::vector<Node> leaves = planLeaves(items, boundsM, maxTriangles);
        plan.tiles.resize(leaves.size());
        plan.members.resize(leaves.size());
        const float inf = std::numeric_limits<float>::infinity();
        for (std::size_t k = 0; k < leaves.size(); ++k) {
            Tile &t = plan.tiles[k];
            t.level = leaves[k].level, t.x = leaves[k].x, t.y = leaves[k].y;
            t.boundsM = {inf, inf, inf, -inf, -inf, -inf};
            std::vector<std::uint64_t> made(std::size_t(split.size()), 0);
            for (auto i : leaves[k].items) {
                for (int a = 0; a < 3; ++a)
                    t.boundsM[a] = std::min(t.boundsM[a], items[i]->boundsM[a]),
                    t.boundsM[a + 3] = std::max(t.boundsM[a + 3], items[i]->boundsM[a + 3]);
                made[std::size_t(maker(i))] += items[i]->triangleCount() + 1;
            }
            t.encoder = std::int32_t(std::max_element(made.begin(), made.end()) - made.begin());
        }
        if (split.size() > 1) {
            std::vector<wire::Writer> w(std::size_t(split.size()));
            for (std::size_t r = 1; r < w.size(); ++r)
                w[r].pod(std::uint64_t(leaves.size()));
            for (std::size_t r = 1; r < w.size(); ++r)
                for (const Tile &t : plan.tiles)
                    w[r].pod(t);
            for (std::size_t k = 0; k < leaves.size(); ++k) {
                if (plan.tiles[k].encoder == 0) { // its members here
                    for (auto i : leaves[k].items)
                        plan.members[k].push_back(
                            {maker(i) == 0 ? i : Member::kBorrowed, items[i]->featureId, maker(i)});
                    continue;
                }
                wire::Writer &to = w[std::size_t(plan.tiles[k].encoder)];
                to.pod(std::uint64_t(k)), to.pod(std::uint64_t(leaves[k].items.size()));
                for (auto i : leaves[k].items)
                    to.pod(Member{Member::kBorrowed, items[i]->featureId, maker(i)});
            }
            for (std::size_t r = 1; r < w.size(); ++r)
                w[r].pod(std::uint64_t(std::numeric_limits<std::uint64_t>::max())); // tiles end
            for (std::size_t k = 0; k < leaves.size(); ++k)
                for (auto i : leaves[k].items)
                    if (maker(i) != plan.tiles[k].encoder) {
                        if (maker(i) == 0)
                            plan.sends.emplace_back(i, plan.tiles[k].encoder);
                        else
                            w[std::size_t(maker(i))].pod(items[i]->featureId),
                                w[std::size_t(maker(i))].pod(plan.tiles[k].encoder);
                    }
            for (std::size_t r = 1; r < w.size(); ++r)
                perRank[r] = std::move(w[r].bytes());
        } else {
            for (std::size_t k = 0; k < leaves.size(); ++k)
                for (auto i : leaves[k].items)
                    plan.members[k].push_back({i, items[i]->featureId, 0});
        }
    }
    if (split.size() <= 1) return plan;
    auto incoming = split.allToAll(std::move(perRank));
    if (me == 0) return plan;
    const auto fail = [] {
        throw std::runtime_error("rank 0 sent a tile plan that does not decode");
    };
    // This rank's items by feature id (they are in id order).
    const auto localOf = [&](std::uint32_t id) {
        const auto it =
            std::lower_bound(items.begin(), items.end(), id,
                             [](const ItemMesh *m, std::uint32_t x) { return m->featureId < x; });
        return it != items.end() && (*it)->featureId == id ? std::uint32_t(it - items.begin())
                                                           : Member::kBorrowed;
    };
    wire::Reader rd(incoming[0]);
    std::uint64_t count = 0;
    if (!rd.pod(count) || count > incoming[0].size() / sizeof(Tile)) fail();
    plan.tiles.resize(std::size_t(count));
    plan.members.resize(std::size_t(count));
    for (Tile &t : plan.tiles)
        if (!rd.pod(t) || t.encoder < 0 || t.encoder >= split.size()) fail();
    for (std::uint64_t k = 0; rd.pod(k) && k != std::numeric_limits<std::uint64_t>::max();) {
        std::uint64_t n = 0;
        if (k >= count || plan.tiles[k].encoder != me || !plan.members[k].empty() || !rd.pod(n) ||
            n == 0 || n > incoming[0].size() / sizeof(Member))
            fail();
        plan.members[k].resize(std::size_t(n));
        for (Member &m : plan.members[k]) {
            if (!rd.pod(m) || m.maker < 0 || m.maker >= split.size()) fail();
            m.local = m.maker == me ? localOf(m.featureId) : Member::kBorrowed;
            if (m.maker == me && m.local == Member::kBorrowed) fail();
        }
    }
    while (rd.ok() && !rd.done()) {
        std::uint32_t id = 0;
        std::int32_t encoder = 0;
        if (!rd.pod(id) || !rd.pod(encoder) || encoder < 0 || encoder >= split.size() ||
            encoder == me)
            fail();
        const std::uint32_t i = localOf(id);
        if (i == Member::kBorrowed) fail();
        plan.sends.emplace_back(i, encoder);
    }
    if (!rd.ok()) fail();
    // Each of this rank's items is in one tile: encoded here, or sent.
    std::size_t planned = plan.sends.size();
    for (const auto &tileMembers : plan.members)
        for (const Member &m : tileMembers)
            planned += m.local != Member::kBorrowed ? 1 : 0;
    if (planned != items.size()) fail();
    return plan;
}

// `owned`: the same items, mutable, whose geometry is released once encoded or sent (null:
// kept).
Result<void> tileSpanImpl(const std::vector<const ItemMesh *> &items,
                          const std::vector<ItemMesh *> *owned, std::uint32_t loa,
                          std::uint32_t lastLoa, const std::array<double, 4> &boundsM,
                          const Settings &s, TileSet &out, double planQuantumM,
                          const Split &split) {
    SpanPlan plan = planSpan(items, boundsM, s.maxTileTriangles, split);
    // The makers send the geometry of their items in the others' tiles.
    std::unordered_map<std::uint32_t, ItemMesh> borrowed;
    if (split.size() > 1) {
        std::vector<wire::Writer> outgoing(std::size_t(split.size()));
        for (const auto &[i, encoder] : plan.sends) {
            outgoing[std::size_t(encoder)].pod(items[i]->featureId);
            wire::write(outgoing[std::size_t(encoder)], *items[i]);
            if (owned) (*owned)[i]->release(); // it travels as bytes now
        }
        decltype(plan.sends)().swap(plan.sends);
        std::unordered_map<std::uint32_t, std::int32_t> expected; // id -> maker
        for (const auto &tileMembers : plan.members)
            for (const Member &m : tileMembers)
                if (m.local == Member::kBorrowed) expected.emplace(m.featureId, m.maker);
        std::vector<std::vector<std::uint8_t>> perRank;
        for (wire::Writer &w : outgoing)
            perRank.push_back(std::move(w.bytes()));
        auto incoming = split.allToAll(std::move(perRank));
        for (std::size_t r = 0; r < incoming.size(); ++r) {
            wire::Reader rd(incoming[r]);
            while (rd.ok() && !rd.done()) {
                std::uint32_t id = 0;
                ItemMesh m;
                const bool read = rd.pod(id);
                const auto it = expected.find(id);
                if (!read || it == expected.end() || it->second != int(r) || borrowed.count(id) ||
                    !wire::read(rd, m))
                    throw std::runtime_error("rank " + std::to_string(r) +
                                             " sent tile geometry that does not decode");
                borrowed[id] = std::move(m);
            }
            std::vector<std::uint8_t>().swap(incoming[r]); // decoded: the bytes are spare
        }
        if (borrowed.size() != expected.size())
            throw std::runtime_error("rank " + std::to_string(split.rank()) + " received " +
                                     std::to_string(borrowed.size()) + " of " +
                                     std::to_string(expected.size()) + " items of its tiles");
    }
    // Every rank gets each tile's summary (whether it encoded, its triangles); the bytes go to
    // rank 0 only, which writes the pack: on every rank they would be the whole pack again.
    std::vector<std::vector<std::uint8_t>> blobs(plan.tiles.size());
    std::vector<int> encoder(plan.tiles.size());
    for (std::size_t k = 0; k < plan.tiles.size(); ++k)
        encoder[k] = plan.tiles[k].encoder;
    std::vector<Encoded> encoded = mapOwned<Encoded>(
        split, plan.tiles.size(), [&](std::size_t k) { return encoder[k]; },
        resolveThreads(s.threads),
        [&](std::size_t k) {
            Encoded e;
            std::vector<const ItemMesh *> ptrs;
            for (const Member &m : plan.members[k])
                ptrs.push_back(m.local == Member::kBorrowed ? &borrowed.at(m.featureId)
                                                            : items[m.local]);
            Result<std::vector<std::uint8_t>> blob;
            if (s.prisms) {
                auto mesh = encodePrisms(ptrs, planQuantumM, s.prismQuantumZM);
                if (!mesh) {
                    e.error = mesh.error();
                    return e;
                }
                e.tris = mesh->triangles;
                blob = writeTileGlb(*mesh);
            } else {
                blob = encodeGlb(ptrs, s.quantizationBits, e.tris, s.codec);
            }
            if (!blob) {
                e.error = blob.error();
                return e;
            }
            e.ok = true;
            blobs[k] = std::move(*blob);
            if (owned) // each item is in one tile: the tasks release disjoint items
                for (const Member &m : plan.members[k])
                    (m.local == Member::kBorrowed ? borrowed.at(m.featureId) : *(*owned)[m.local])
                        .release();
            return e;
        });
    for (const Encoded &e : encoded)
        if (!e.ok) return tl::unexpected(e.error); // on every rank alike
    if (split.size() > 1) gatherTilesToWriter(blobs, encoder, split);
    for (std::size_t k = 0; k < plan.tiles.size(); ++k) {
        const Tile &tile = plan.tiles[k];
        pack::TileEntry t;
        t.loa = loa;
        t.lastLoa = lastLoa;
        t.level = tile.level;
        t.x = tile.x;
        t.y = tile.y;
        t.boundsM = tile.boundsM;
        t.triangleCount = encoded[k].tris;
        out.entries.push_back(t);
        out.blobs.push_back(std::move(blobs[k]));
    }
    return {};
}

} // namespace

} // namespace loamap::prep
