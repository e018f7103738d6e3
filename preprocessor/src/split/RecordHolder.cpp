// SPDX-License-Identifier: MIT
#include "split/RecordHolder.h"

#include <array>
#include <utility>

namespace loamap::prep {

bool holdsEveryRecord(const Split &split) { return split.rank() == 0; }

void shareCellStatistics(LoaLevel &loa, const Split &split) {
    if (split.size() <= 1) return;
    std::vector<std::array<double, 3>> sums;
    if (holdsEveryRecord(split))
        for (const Cell &c : loa.cells)
            sums.push_back({c.sumHA, c.sumA, c.sumH2A});
    sums = fromRecordHolder(std::move(sums), split, "cell statistics");
    if (sums.size() != loa.cells.size())
        throw std::runtime_error("rank 0 sent the statistics of " + std::to_string(sums.size()) +
                                 " cells, not " + std::to_string(loa.cells.size()));
    for (std::size_t c = 0; c < sums.size(); ++c)
        loa.cells[c].sumHA = sums[c][0], loa.cells[c].sumA = sums[c][1],
        loa.cells[c].sumH2A = sums[c][2];
}

void shareScaleAndLandmarks(Generalization &g, const SourceData &data, const Split &split) {
    if (split.size() <= 1) return;
    const auto bytes = fromRank0(split, [&](wire::Writer &w) {
        w.pods(g.scale.edgesM), w.pods(g.scale.typicalSizeM);
        w.pod(std::uint64_t(g.landmarks.size()));
        for (const LandmarkInfo &l : g.landmarks) {
            w.pod(std::uint64_t(l.building)), w.pod(l.weight), w.pod(l.radiusM);
            wire::writeRecord(w, l.record);
        }
    });
    if (holdsEveryRecord(split)) return;
    wire::Reader rd(bytes);
    std::uint64_t n = 0;
    bool ok =
        rd.pods(g.scale.edgesM) && rd.pods(g.scale.typicalSizeM) && rd.pod(n) && n <= bytes.size();
    g.landmarks.assign(ok ? n : 0, {});
    for (std::size_t i = 0; i < g.landmarks.size(); ++i) {
        LandmarkInfo &l = g.landmarks[i];
        std::uint64_t building = 0;
        ok = ok && rd.pod(building) && rd.pod(l.weight) && rd.pod(l.radiusM) &&
             wire::readRecord(rd, l.record);
        l.building = std::size_t(building);
        // In building order (Generalization::landmarkOf searches them), each a building.
        ok = ok && l.building < buildingCount(data, split) &&
             (i == 0 || l.building > g.landmarks[i - 1].building);
    }
    if (!ok || !rd.done())
        throw std::runtime_error("rank 0 sent the LOA scale and landmarks that do not decode");
}

void write(wire::Writer &w, const LandmarkShape &l) {
    wire::write(w, l.footprint), w.pod(l.radiusM), w.str(l.name);
}
bool read(wire::Reader &r, LandmarkShape &l) {
    return wire::read(r, l.footprint) && r.pod(l.radiusM) && r.str(l.name);
}

void write(wire::Writer &w, const PartShape &p) { wire::write(w, p.shape); }
bool read(wire::Reader &r, PartShape &p) { return wire::read(r, p.shape); }

std::vector<PartHead> partsFromRecordHolder(std::vector<PartHead> heads, std::size_t cells,
                                            const Split &split) {
    heads = fromRecordHolder(std::move(heads), split, "the parts of LOA1's blocks");
    for (const PartHead &h : heads)
        if (h.cell >= cells) throw std::runtime_error("rank 0 sent a part of a cell that is not");
    return heads;
}

const Polygon &PartFootprints::footprint(const SourceData &data, const Split &split,
                                         std::uint32_t index) const {
    const auto slot = slotOf(data, split, index);
    return !slot || data.buildings[*slot].away ? lent.at(index) : data.buildings[*slot].footprint();
}

PartFootprints footprintsOfParts(const SourceData &data,
                                 std::vector<std::vector<std::uint32_t>> closes,
                                 const std::vector<double> &costs, const Split &split) {
    PartFootprints out;
    if (split.size() <= 1) {
        out.closes = std::move(closes);
        return out;
    }
    Lent lent = lendFootprints(data, closes, dealLargestFirst(costs, split.groups()), split);
    out.closes = std::move(lent.needs);
    out.lent = std::move(lent.footprints);
    return out;
}

} // namespace loamap::prep
