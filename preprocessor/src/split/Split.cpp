// SPDX-License-Identifier: MIT
#include "split/Split.h"

#include "features/scene.h"

#include <algorithm>
#include <cmath>

namespace loamap::prep {

namespace {

class LocalSplit final : public Split {
  public:
    int rank() const override { return 0; }
    int size() const override { return 1; }
    std::vector<std::vector<std::uint8_t>>
    allGather(std::vector<std::uint8_t> mine) const override {
        std::vector<std::vector<std::uint8_t>> all;
        all.push_back(std::move(mine));
        return all;
    }
    std::vector<std::vector<std::uint8_t>>
    allToAll(std::vector<std::vector<std::uint8_t>> perRank) const override {
        perRank.resize(1);
        return perRank;
    }
};

std::uint32_t spreadBits(std::uint32_t v) {
    v &= 0xFFFF;
    v = (v | (v << 8)) & 0x00FF00FF;
    v = (v | (v << 4)) & 0x0F0F0F0F;
    v = (v | (v << 2)) & 0x33333333;
    v = (v | (v << 1)) & 0x55555555;
    return v;
}

std::array<double, 4> buildingExtent(const SourceData &data) {
    if (data.buildings.empty()) return data.boundsM;
    std::array<double, 4> e{1e300, 1e300, -1e300, -1e300};
    for (const Building &b : data.buildings) {
        e[0] = std::min(e[0], b.centroidM.x), e[1] = std::min(e[1], b.centroidM.y);
        e[2] = std::max(e[2], b.centroidM.x), e[3] = std::max(e[3], b.centroidM.y);
    }
    return e;
}

int levelFor(int ranks) {
    int level = 5;
    // 4^level tiles, at least 128 per rank: a rank's run ends within a tile of its share.
    while (level < 15 && (std::uint64_t(1) << (2 * level)) / 16 < 8 * std::uint64_t(ranks))
        ++level;
    return level;
}

} // namespace

const Split &Split::local() {
    static const LocalSplit one;
    return one;
}

double rank0ShareOf(const SourceData &data, int ranks) {
    if (ranks <= 1) return 1.0;
    // Bytes rank 0 holds for every building, beside its shards (the writer's tables), and
    // bytes an owner holds for its own buildings, by footprint vertex (see the header).
    constexpr double kTablesPerBuilding =
        sizeof(Building) + sizeof(pack::Feature) + sizeof(ItemMesh);
    double tables = 0.0, owned = 0.0;
    for (const Building &b : data.buildings)
        tables += kTablesPerBuilding,
            owned += kOwnerBytesPerFootprintVertex * b.footprintVertices();
    if (!(owned > 0.0)) return 1.0 / ranks;
    return std::clamp((owned - (ranks - 1) * tables) / (ranks * owned), 0.0, 1.0 / ranks);
}

ShardGrid::ShardGrid(const SourceData &data, int ranks)
    : mLevel(levelFor(std::max(ranks, 1))), mRanks(std::max(ranks, 1)) {
    mRank0Share = rank0ShareOf(data, mRanks);
    mExtent = buildingExtent(data);
    std::vector<double> weight(std::size_t(1) << (2 * mLevel), 0.0);
    if (mRanks > 1)
        for (const Building &b : data.buildings)
            weight[shardOf(b.centroidM)] += 1.0;
    deal(weight);
}

ShardGrid::ShardGrid(const std::array<double, 4> &extentM, int level, int ranks, double rank0Share)
    : mExtent(extentM), mLevel(std::clamp(level, 0, 15)), mRanks(std::max(ranks, 1)),
      mRank0Share(rank0Share < 0.0 ? 1.0 / mRanks : rank0Share) {
    deal({});
}

void ShardGrid::deal(const std::vector<double> &weight) {
    const std::size_t n = std::size_t(1) << (2 * mLevel);
    mOwner.assign(n, 0);
    if (mRanks <= 1) return;
    double total = 0.0;
    for (const double w : weight)
        total += w;
    const bool even = !(total > 0.0) || weight.size() != n;
    if (even) total = double(n);
    // Tile s goes to the rank whose share of the total holds the middle of its weight.
    const double share0 = std::clamp(mRank0Share, 0.0, 1.0 / mRanks);
    const double other = (1.0 - share0) / (mRanks - 1);
    double before = 0.0;
    for (std::size_t s = 0; s < n; ++s) {
        const double w = even ? 1.0 : weight[s];
        const double m = (before + 0.5 * w) / total;
        mOwner[s] = m < share0 ? 0 : std::min(mRanks - 1, 1 + int((m - share0) / other));
        before += w;
    }
}

std::uint32_t ShardGrid::shardOf(glm::dvec2 p) const {
    const int side = 1 << mLevel;
    auto cell = [&](double v, double lo, double hi) {
        if (!(hi > lo)) return 0;
        const double t = std::floor((v - lo) / (hi - lo) * side);
        return int(std::clamp(t, 0.0, double(side - 1)));
    };
    const int i = cell(p.x, mExtent[0], mExtent[2]), j = cell(p.y, mExtent[1], mExtent[3]);
    return spreadBits(std::uint32_t(i)) | (spreadBits(std::uint32_t(j)) << 1);
}

std::size_t keepOwnShards(SourceData &data, const Split &split) {
    if (split.size() <= 1) return data.buildings.size();
    Holding &holding = split.holding();
    if (holding.shards) return data.buildings.size(); // done already
    auto shards = std::make_shared<const ShardGrid>(data, split.size());
    holding.shards = shards;
    const int me = split.rank();
    std::size_t kept = 0;
    if (me == 0) { // it writes every feature: every record, and every name
        for (Building &b : data.buildings) {
            if (b.away || shards->ownerOfPoint(b.centroidM) == 0) {
                kept += b.away ? 0 : 1;
                continue;
            }
            b.goAway(true);
        }
        split.addHeld(data.buildings.size(), kept, 0);
        return kept;
    }
    Holding::Buildings held;
    held.total = data.buildings.size();
    if (!data.buildings.empty()) {
        held.commonSource = data.buildings[0].source;
        for (const Building &b : data.buildings)
            if (b.source != data.buildings[0].source) held.commonSource = -1;
    }
    for (std::size_t i = 0; i < data.buildings.size(); ++i)
        if (!data.buildings[i].away && shards->ownerOfPoint(data.buildings[i].centroidM) == me)
            held.indices.push_back(std::uint32_t(i));
    std::vector<Building> own;
    own.reserve(held.indices.size()); // exact: the part this rank holds
    for (const std::uint32_t i : held.indices)
        own.push_back(std::move(data.buildings[i]));
    data.buildings = std::move(own);
    split.addHeld(held.total, data.buildings.size(), 0);
    holding.buildings = std::move(held);
    return data.buildings.size();
}

Lent lendFootprints(const SourceData &data, const std::vector<std::vector<std::uint32_t>> &needs,
                    const std::vector<int> &group, const Split &split) {
    Lent out;
    out.needs.resize(group.size());
    if (split.size() <= 1) {
        out.needs = needs;
        return out;
    }
    const int me = split.rank();
    std::vector<std::vector<int>> ranksOf(std::size_t(split.groups()));
    for (int r = 0; r < split.size(); ++r)
        ranksOf[std::size_t(split.groupOf(r))].push_back(r);
    // Rank 0 (every building's record) tells each rank the needs of its group's items and
    // which of its footprints go to which rank.
    std::vector<std::vector<std::uint8_t>> plan(std::size_t(split.size()));
    if (me == 0) {
        const ShardGrid shards = shardsOf(data, split);
        std::vector<wire::Writer> items(plan.size());
        // (receiving rank << 32 | building), sorted: one footprint once per rank.
        std::vector<std::vector<std::uint64_t>> lend(plan.size());
        for (std::size_t j = 0; j < needs.size() && j < group.size(); ++j) {
            if (group[j] < 0 || group[j] >= split.groups()) continue;
            for (const int r : ranksOf[std::size_t(group[j])])
                items[std::size_t(r)].pod(std::uint64_t(j)), items[std::size_t(r)].pods(needs[j]);
            for (const std::uint32_t bi : needs[j]) {
                const int owner = shards.ownerOfPoint(buildingAt(data, split, bi).centroidM);
                for (const int r : ranksOf[std::size_t(group[j])])
                    if (r != owner) lend[std::size_t(owner)].push_back(std::uint64_t(r) << 32 | bi);
            }
        }
        for (std::size_t r = 0; r < plan.size(); ++r) {
            std::sort(lend[r].begin(), lend[r].end());
            lend[r].erase(std::unique(lend[r].begin(), lend[r].end()), lend[r].end());
            wire::Writer w;
            w.pods(items[r].bytes()), w.pods(lend[r]);
            plan[r] = std::move(w.bytes());
        }
    }
    const auto planned = split.allToAll(std::move(plan));
    wire::Reader rd(planned[0]);
    std::vector<std::uint8_t> itemBytes;
    std::vector<std::uint64_t> lend;
    if (!rd.pods(itemBytes) || !rd.pods(lend) || !rd.done())
        throw std::runtime_error("rank 0 sent a plan of footprints that does not decode");
    std::vector<std::uint32_t> want;
    for (wire::Reader ri(itemBytes); ri.ok() && !ri.done();) {
        std::uint64_t j = group.size();
        std::vector<std::uint32_t> list;
        if (!ri.pod(j) || j >= group.size() || !ri.pods(list) || group[j] != split.groupOf(me))
            throw std::runtime_error("rank 0 sent a plan of footprints that does not decode");
        for (const std::uint32_t bi : list) {
            const auto slot = slotOf(data, split, bi);
            if (!slot || data.buildings[*slot].away) want.push_back(bi);
        }
        out.needs[j] = std::move(list);
    }
    // The owners send.
    std::vector<wire::Writer> send(std::size_t(split.size()));
    for (const std::uint64_t pair : lend) {
        const auto to = std::int64_t(pair >> 32);
        const auto bi = std::uint32_t(pair & 0xFFFFFFFFu);
        const auto slot = slotOf(data, split, bi);
        if (to < 0 || to >= split.size() || to == me)
            throw std::runtime_error("rank 0 sent a plan of footprints that does not decode");
        if (!slot || data.buildings[*slot].away) continue; // not here: the receiver says so
        send[std::size_t(to)].pod(bi);
        wire::write(send[std::size_t(to)], data.buildings[*slot].footprint());
    }
    std::vector<std::vector<std::uint8_t>> bytes(send.size());
    for (std::size_t r = 0; r < send.size(); ++r)
        bytes[r] = std::move(send[r].bytes());
    std::sort(want.begin(), want.end());
    want.erase(std::unique(want.begin(), want.end()), want.end());
    const auto got = split.allToAll(std::move(bytes));
    for (std::size_t r = 0; r < got.size(); ++r) {
        wire::Reader rf(got[r]);
        while (rf.ok() && !rf.done()) {
            std::uint32_t bi = 0;
            Polygon p;
            if (!rf.pod(bi) || !wire::read(rf, p) ||
                !std::binary_search(want.begin(), want.end(), bi) || out.footprints.count(bi))
                throw std::runtime_error("rank " + std::to_string(r) +
                                         " sent footprints that do not decode");
            out.footprints[bi] = std::move(p);
        }
    }
    for (const std::uint32_t bi : want)
        if (!out.footprints.count(bi))
            throw std::runtime_error("the footprint of building " + std::to_string(bi) +
                                     " did not arrive from the rank owning its shard");
    split.addHeld(0, 0, out.footprints.size());
    return out;
}

std::vector<int> dealLargestFirst(const std::vector<double> &costs, int ranks) {
    std::vector<std::size_t> order(costs.size());
    for (std::size_t j = 0; j < order.size(); ++j)
        order[j] = j;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return costs[a] > costs[b]; });
    std::vector<double> load(std::size_t(std::max(ranks, 1)), 0.0);
    std::vector<int> owner(costs.size(), 0);
    for (std::size_t j : order) {
        const auto least = std::min_element(load.begin(), load.end());
        owner[j] = int(least - load.begin());
        *least += costs[j];
    }
    return owner;
}

} // namespace loamap::prep
