// SPDX-License-Identifier: MIT
#include "RoadColumns.h"

#include <loamap/pack/Varint.h>

#include <cmath>

namespace loamap::pack {

namespace {

constexpr std::int64_t kMaxCoordinate = std::int64_t(1) << 40; // in quanta: far beyond a city

std::int64_t quantize(float m) { return std::llround(double(m) / kRoadQuantumM); }
std::int64_t quantizeHeight(float m) { return std::llround(double(m) / kRoadHeightQuantumM); }

bool within(std::int64_t v, std::int64_t limit) { return v > -limit && v < limit; }

void text(VarintWriter &w, const std::string &s) {
    const std::size_t n = std::min<std::size_t>(s.size(), kMaxRoadText);
    w.v(n);
    for (std::size_t i = 0; i < n; ++i)
        w.u8(std::uint8_t(s[i]));
}

bool readText(VarintReader &r, std::string &out) {
    const std::uint64_t n = r.v();
    if (r.failed() || n > kMaxRoadText || n > r.remaining()) return false;
    out.resize(std::size_t(n));
    for (char &c : out)
        c = char(r.u8());
    return !r.failed();
}

} // namespace

RoadSummary summarizeRoads(const RoadNetwork &n) {
    RoadSummary s;
    s.roads = n.roads.size();
    std::vector<std::uint32_t> seenBy(n.nodesM.size(), 0), lastRoad(n.nodesM.size(), 0);
    for (std::size_t r = 0; r < n.roads.size(); ++r) {
        const NetworkRoad &road = n.roads[r];
        s.named += road.name.empty() ? 0 : 1;
        for (std::size_t i = 0; i < road.nodes.size(); ++i) {
            const std::uint32_t k = road.nodes[i];
            if (k >= n.nodesM.size()) continue;
            if (seenBy[k] == 0 || lastRoad[k] != r + 1)
                ++seenBy[k], lastRoad[k] = std::uint32_t(r + 1);
            if (i > 0 && road.nodes[i - 1] < n.nodesM.size()) {
                const auto &a = n.nodesM[road.nodes[i - 1]], &b = n.nodesM[k];
                s.lengthM += std::hypot(double(b[0]) - a[0], double(b[1]) - a[1]);
            }
        }
    }
    for (std::uint32_t c : seenBy)
        s.junctions += c >= 2 ? 1 : 0;
    return s;
}

std::vector<std::uint8_t> encodeRoadNetwork(const RoadNetwork &n) {
    VarintWriter w;
    w.v(n.nodesM.size());
    const bool heights = !n.nodeHeightsM.empty() && n.nodeHeightsM.size() == n.nodesM.size();
    w.u8(heights ? 1 : 0);
    // Nodes are numbered in the order the roads first name them: a point is either the next
    // new node, stored where it is, or one named before, referred to by how far back it is.
    constexpr std::uint32_t kUnnamed = 0xFFFFFFFFu;
    std::vector<std::uint32_t> number(n.nodesM.size(), kUnnamed);
    std::uint32_t named = 0;
    std::int64_t x = 0, y = 0, z = 0, osm = 0;
    auto put = [&](std::size_t k) {
        const std::int64_t qx = quantize(n.nodesM[k][0]), qy = quantize(n.nodesM[k][1]);
        w.z(qx - x), w.z(qy - y);
        x = qx, y = qy;
        if (!heights) return;
        const std::int64_t qz = quantizeHeight(n.nodeHeightsM[k]);
        w.z(qz - z);
        z = qz;
    };
    for (const NetworkRoad &r : n.roads) {
        w.z(r.osmId - osm);
        osm = r.osmId;
        w.u8(r.roadClass);
        w.u8(r.flags);
        w.u8(r.firstLoa);
        w.u8(r.lastLoa);
        text(w, r.name);
        text(w, r.ref);
        w.v(r.nodes.size());
        for (std::uint32_t k : r.nodes) {
            if (k >= number.size()) { // no such node: a reference the reader refuses
                w.v(std::uint64_t(named) + 1);
                continue;
            }
            if (number[k] != kUnnamed) {
                w.v(named - number[k]);
                x = quantize(n.nodesM[k][0]), y = quantize(n.nodesM[k][1]);
                continue;
            }
            number[k] = named++;
            w.v(0);
            put(k);
        }
    }
    for (std::size_t k = 0; k < n.nodesM.size(); ++k) // nodes no road names, last
        if (number[k] == kUnnamed) put(k);
    return std::move(w.bytes());
}

Result<RoadNetwork> decodeRoadNetwork(std::span<const std::uint8_t> payload, std::uint32_t count) {
    auto bad = [](const std::string &what) -> Result<RoadNetwork> {
        return fail(ErrorCode::BadFormat, "road network: " + what);
    };
    VarintReader r(payload);
    RoadNetwork out;
    const std::uint64_t nodes = r.v();
    // Each node takes two bytes at least, each road seven.
    if (r.failed() || nodes > kMaxRoadNodes || nodes > r.remaining() / 2)
        return bad("node count is invalid");
    if (count > kMaxRoads || count > r.remaining() / 7) return bad("road count is invalid");
    const std::uint8_t heights = r.u8();
    if (heights > 1) return bad("unknown node height flag");
    out.nodesM.reserve(std::size_t(nodes));
    if (heights) out.nodeHeightsM.reserve(std::size_t(nodes));
    std::int64_t x = 0, y = 0, z = 0;
    std::vector<std::array<std::int64_t, 2>> at; // each node in quanta
    at.reserve(std::size_t(nodes));
    auto take = [&]() -> bool {
        const std::int64_t dx = r.z(), dy = r.z();
        if (!within(dx, 2 * kMaxCoordinate) || !within(dy, 2 * kMaxCoordinate)) return false;
        x += dx, y += dy;
        if (!within(x, kMaxCoordinate) || !within(y, kMaxCoordinate)) return false;
        at.push_back({x, y});
        out.nodesM.push_back({float(double(x) * kRoadQuantumM), float(double(y) * kRoadQuantumM)});
        if (!heights) return !r.failed();
        constexpr std::int64_t kMaxHeight = 200000; // decimetres: 20 km
        const std::int64_t dz = r.z();
        if (!within(dz, 2 * kMaxHeight)) return false;
        z += dz;
        if (!within(z, kMaxHeight)) return false;
        out.nodeHeightsM.push_back(float(double(z) * kRoadHeightQuantumM));
        return !r.failed();
    };
    out.roads.resize(count);
    std::int64_t osm = 0;
    for (NetworkRoad &road : out.roads) {
        const std::int64_t d = r.z();
        constexpr std::int64_t kMaxOsm = std::int64_t(1) << 62;
        if (!within(d, kMaxOsm)) return bad("OSM id out of range");
        osm += d; // both within 2^62: no overflow
        if (!within(osm, kMaxOsm)) return bad("OSM id out of range");
        road.osmId = osm;
        road.roadClass = r.u8();
        road.flags = r.u8();
        road.firstLoa = r.u8();
        road.lastLoa = r.u8();
        if (road.roadClass > 5) return bad("road class above 5");
        if (road.flags & ~kRoadFlagsKnown) return bad("unknown road flags");
        if (!readText(r, road.name) || !readText(r, road.ref)) return bad("name or ref is invalid");
        const std::uint64_t points = r.v();
        if (r.failed() || points < 2 || points > r.remaining())
            return bad("point count is invalid");
        road.nodes.resize(std::size_t(points));
        for (std::uint32_t &k : road.nodes) {
            const std::uint64_t back = r.v();
            if (r.failed() || back > at.size()) return bad("node index out of range");
            if (back == 0) {
                if (at.size() >= nodes) return bad("more nodes than the section counts");
                if (!take()) return bad("node out of range");
                k = std::uint32_t(at.size() - 1);
            } else {
                k = std::uint32_t(at.size() - back);
                x = at[k][0], y = at[k][1];
            }
        }
    }
    while (at.size() < nodes)
        if (!take()) return bad("node out of range");
    if (r.failed()) return bad("section ends inside a road");
    if (r.remaining() != 0) return bad("trailing bytes");
    return out;
}

} // namespace loamap::pack
