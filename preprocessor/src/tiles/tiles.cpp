// SPDX-License-Identifier: MIT
#include "tiles/tiles.h"

#include "generalize/loascale.h"
#include "split/SceneWire.h"
#include "split/Split.h"
#include "split/TileSpans.h"
#include "tiles/codec/MeshEncoders.h"

#include <loamap/Parallel.h>

#include <algorithm>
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

namespace {

// The quadtree by item centre: each item lives in exactly one leaf (no splitting of meshes),
// so a tile's bounds are the union of its items' bounds. Leaves in (level, y, x) order.
std::vector<TileNode> planLeaves(const std::vector<const ItemMesh *> &items,
                                 const std::array<double, 4> &boundsM, std::size_t maxTriangles) {
    std::vector<TileNode> leaves;
    std::vector<TileNode> stack;
    TileNode root{0, 0, 0, boundsM, {}};
    for (std::uint32_t i = 0; i < items.size(); ++i)
        root.items.push_back(i);
    stack.push_back(std::move(root));
    while (!stack.empty()) {
        TileNode n = std::move(stack.back());
        stack.pop_back();
        std::size_t tris = 0;
        for (auto i : n.items)
            tris += items[i]->triangleCount();
        if (tris <= maxTriangles || n.items.size() <= 1 || n.level >= 12) {
            if (!n.items.empty()) leaves.push_back(std::move(n));
            continue;
        }
        const double mx = 0.5 * (n.b[0] + n.b[2]), my = 0.5 * (n.b[1] + n.b[3]);
        TileNode kids[4];
        for (int q = 0; q < 4; ++q) {
            const int qx = q & 1, qy = q >> 1;
            kids[q] =
                TileNode{n.level + 1,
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
    std::sort(leaves.begin(), leaves.end(), [](const TileNode &a, const TileNode &b) {
        return std::tie(a.level, a.y, a.x) < std::tie(b.level, b.y, b.x);
    });
    return leaves;
}

// `owned`: the same items, mutable, whose geometry is released once encoded or sent (null:
// kept).
Result<void> tileSpanImpl(const std::vector<const ItemMesh *> &items,
                          const std::vector<ItemMesh *> *owned, std::uint32_t loa,
                          std::uint32_t lastLoa, const std::array<double, 4> &boundsM,
                          const Settings &s, TileSet &out, double planQuantumM,
                          const Split &split) {
    SpanPlan plan = planSpan(
        items, [&] { return planLeaves(items, boundsM, s.maxTileTriangles); }, split);
    // The makers send the geometry of their items in the others' tiles.
    std::unordered_map<std::uint32_t, ItemMesh> borrowed =
        borrowTileItems(items, owned, plan, split);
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
    gatherTilesToWriter(blobs, encoder, split);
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
