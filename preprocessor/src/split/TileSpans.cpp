// SPDX-License-Identifier: MIT
#include "split/TileSpans.h"

#include "split/SceneWire.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace loamap::prep {

SpanPlan planSpan(const std::vector<const ItemMesh *> &items,
                  const std::function<std::vector<TileNode>()> &planLeaves, const Split &split) {
    SpanPlan plan;
    const int me = split.rank();
    const auto maker = [&](std::uint32_t i) {
        return items[i]->isRemote() ? int(items[i]->remote.rank) : me;
    };
    std::vector<std::vector<std::uint8_t>> perRank(std::size_t(split.size()));
    if (me == 0) {
        const std::vector<TileNode> leaves = planLeaves();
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

std::unordered_map<std::uint32_t, ItemMesh>
borrowTileItems(const std::vector<const ItemMesh *> &items, const std::vector<ItemMesh *> *owned,
                SpanPlan &plan, const Split &split) {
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
    return borrowed;
}

void gatherTilesToWriter(std::vector<std::vector<std::uint8_t>> &blobs,
                         const std::vector<int> &encoder, const Split &split) {
    if (split.size() <= 1) return;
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

} // namespace loamap::prep
