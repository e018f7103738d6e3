// SPDX-License-Identifier: MIT
#include "split/Split.h"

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

ShardGrid::ShardGrid(const SourceData &data, int ranks)
    : mExtent(buildingExtent(data)), mLevel(levelFor(std::max(ranks, 1))),
      mRanks(std::max(ranks, 1)) {
    std::vector<double> weight(std::size_t(1) << (2 * mLevel), 0.0);
    if (mRanks > 1)
        for (const Building &b : data.buildings)
            weight[shardOf(b.centroidM)] += 1.0;
    deal(weight);
}

ShardGrid::ShardGrid(const std::array<double, 4> &extentM, int level, int ranks)
    : mExtent(extentM), mLevel(std::clamp(level, 0, 15)), mRanks(std::max(ranks, 1)) {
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
    double before = 0.0;
    for (std::size_t s = 0; s < n; ++s) {
        const double w = even ? 1.0 : weight[s];
        mOwner[s] = std::min(mRanks - 1, int((before + 0.5 * w) / total * mRanks));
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
    const ShardGrid shards(data, split.size());
    std::size_t kept = 0;
    for (Building &b : data.buildings) {
        if (b.away || shards.ownerOfPoint(b.centroidM) == split.rank()) {
            kept += b.away ? 0 : 1;
            continue;
        }
        b.goAway(split.rank() == 0); // rank 0 writes every feature, with its name
    }
    split.addHeld(data.buildings.size(), kept, 0);
    return kept;
}

std::unordered_map<std::uint32_t, Polygon>
lendFootprints(const SourceData &data, const std::vector<std::vector<std::uint32_t>> &needs,
               const std::vector<int> &group, const Split &split) {
    std::unordered_map<std::uint32_t, Polygon> lent;
    if (split.size() <= 1) return lent;
    const ShardGrid shards(data, split.size());
    const int me = split.rank();
    std::vector<std::vector<int>> ranksOf(std::size_t(split.groups()));
    for (int r = 0; r < split.size(); ++r)
        ranksOf[std::size_t(split.groupOf(r))].push_back(r);
    std::vector<std::vector<std::uint32_t>> send(std::size_t(split.size()));
    std::vector<std::uint32_t> want;
    for (std::size_t j = 0; j < needs.size() && j < group.size(); ++j) {
        if (group[j] < 0 || group[j] >= split.groups()) continue;
        for (const std::uint32_t bi : needs[j]) {
            const Building &b = data.buildings[bi];
            const bool mine = !b.away && shards.ownerOfPoint(b.centroidM) == me;
            for (const int r : ranksOf[std::size_t(group[j])])
                if (r == me && b.away)
                    want.push_back(bi);
                else if (r != me && mine)
                    send[std::size_t(r)].push_back(bi);
        }
    }
    std::vector<std::vector<std::uint8_t>> bytes(send.size());
    for (std::size_t r = 0; r < send.size(); ++r) {
        std::sort(send[r].begin(), send[r].end());
        send[r].erase(std::unique(send[r].begin(), send[r].end()), send[r].end());
        wire::Writer w;
        w.pod(std::uint64_t(send[r].size()));
        for (const std::uint32_t bi : send[r]) {
            w.pod(bi);
            wire::write(w, data.buildings[bi].footprint());
        }
        bytes[r] = std::move(w.bytes());
    }
    const auto got = split.allToAll(std::move(bytes));
    for (std::size_t r = 0; r < got.size(); ++r) {
        if (int(r) == me) continue;
        wire::Reader rd(got[r]);
        std::uint64_t count = 0;
        rd.pod(count);
        for (std::uint64_t k = 0; k < count && rd.ok(); ++k) {
            std::uint32_t bi = 0;
            Polygon p;
            if (!rd.pod(bi) || bi >= data.buildings.size() || !wire::read(rd, p)) break;
            if (data.buildings[bi].away) lent[bi] = std::move(p);
        }
        if (!rd.ok() || !rd.done())
            throw std::runtime_error("rank " + std::to_string(r) +
                                     " sent footprints that do not decode");
    }
    for (const std::uint32_t bi : want)
        if (!lent.count(bi))
            throw std::runtime_error("the footprint of building " +
                                     std::to_string(data.buildings[bi].osmId) +
                                     " did not arrive from the rank owning its shard");
    split.addHeld(0, 0, lent.size());
    return lent;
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
