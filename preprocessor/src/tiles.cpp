// SPDX-License-Identifier: MIT
#include "tiles.h"

#include "abstraction.h"
#include "codec/MeshEncoders.h"
#include "split/SceneWire.h"
#include "split/Split.h"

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

// `owned`: the same items, mutable, whose geometry is released once encoded or sent (null:
// kept).
Result<void> tileSpanImpl(const std::vector<const ItemMesh *> &itemPtrs,
                          const std::vector<ItemMesh *> *owned, std::uint32_t loa,
                          std::uint32_t lastLoa, const std::array<double, 4> &boundsM,
                          const Settings &s, TileSet &out, double planQuantumM,
                          const Split &split) {
    struct ItemRef {
        const ItemMesh *m;
        const ItemMesh *operator->() const { return m; }
    };
    std::vector<ItemRef> items;
    for (const ItemMesh *m : itemPtrs)
        items.push_back({m});
    // Quadtree by item centre: each item lives in exactly one leaf (no splitting of meshes),
    // so a tile's bounds are the union of its items' bounds.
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
        if (tris <= s.maxTileTriangles || n.items.size() <= 1 || n.level >= 12) {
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
    // Each tile is encoded by the rank that made most of its triangles (ties: the lower rank);
    // the others send it the geometry of their items in it. Results stay in leaf order.
    std::vector<int> leafOwner(leaves.size(), 0);
    std::unordered_map<std::uint32_t, ItemMesh> borrowed;
    if (split.size() > 1) {
        const auto maker = [&](std::uint32_t i) {
            return items[i]->isRemote() ? items[i]->remote.rank : split.rank();
        };
        std::vector<wire::Writer> outgoing(std::size_t(split.size()));
        for (std::size_t k = 0; k < leaves.size(); ++k) {
            std::vector<std::uint64_t> made(std::size_t(split.size()), 0);
            for (auto i : leaves[k].items)
                made[std::size_t(maker(i))] += items[i]->triangleCount() + 1;
            leafOwner[k] = int(std::max_element(made.begin(), made.end()) - made.begin());
            if (leafOwner[k] == split.rank()) continue;
            for (auto i : leaves[k].items)
                if (maker(i) == split.rank()) {
                    outgoing[std::size_t(leafOwner[k])].pod(i);
                    wire::write(outgoing[std::size_t(leafOwner[k])], *items[i].m);
                    if (owned) (*owned)[i]->release(); // it travels as bytes now
                }
        }
        std::vector<std::vector<std::uint8_t>> perRank;
        for (wire::Writer &w : outgoing)
            perRank.push_back(std::move(w.bytes()));
        auto incoming = split.allToAll(std::move(perRank));
        for (std::size_t r = 0; r < incoming.size(); ++r) {
            wire::Reader rd(incoming[r]);
            while (rd.ok() && !rd.done()) {
                std::uint32_t i = 0;
                ItemMesh m;
                if (!rd.pod(i) || i >= items.size() || maker(i) != int(r) || !wire::read(rd, m))
                    throw std::runtime_error("rank " + std::to_string(r) +
                                             " sent tile geometry that does not decode");
                borrowed[i] = std::move(m);
            }
            std::vector<std::uint8_t>().swap(incoming[r]); // decoded: the bytes are spare
        }
    }
    // Every rank gets each tile's summary (whether it encoded, its triangles); the bytes go to
    // rank 0 only, which writes the pack: on every rank they would be the whole pack again.
    std::vector<std::vector<std::uint8_t>> blobs(leaves.size());
    std::vector<Encoded> encoded = mapOwned<Encoded>(
        split, leaves.size(), [&](std::size_t k) { return leafOwner[k]; },
        resolveThreads(s.threads),
        [&](std::size_t k) {
            Encoded e;
            std::vector<const ItemMesh *> ptrs;
            for (auto i : leaves[k].items)
                ptrs.push_back(items[i]->isRemote() ? &borrowed.at(i) : items[i].m);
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
            if (owned) // each item is in one leaf: the tasks release disjoint items
                for (auto i : leaves[k].items)
                    (items[i]->isRemote() ? borrowed.at(i) : *(*owned)[i]).release();
            return e;
        });
    for (const Encoded &e : encoded)
        if (!e.ok) return tl::unexpected(e.error); // on every rank alike
    if (split.size() > 1) gatherTilesToWriter(blobs, leafOwner, split);
    for (std::size_t k = 0; k < leaves.size(); ++k) {
        const Encoded &e = encoded[k];
        const Node &n = leaves[k];
        pack::TileEntry t;
        t.loa = loa;
        t.lastLoa = lastLoa;
        t.level = n.level;
        t.x = n.x;
        t.y = n.y;
        const float inf = std::numeric_limits<float>::infinity();
        t.boundsM = {inf, inf, inf, -inf, -inf, -inf};
        for (auto i : n.items)
            for (int a = 0; a < 3; ++a)
                t.boundsM[a] = std::min(t.boundsM[a], items[i]->boundsM[a]),
                t.boundsM[a + 3] = std::max(t.boundsM[a + 3], items[i]->boundsM[a + 3]);
        t.triangleCount = e.tris;
        out.entries.push_back(t);
        out.blobs.push_back(std::move(blobs[k]));
    }
    return {};
}

} // namespace

} // namespace loamap::prep
