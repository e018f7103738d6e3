// SPDX-License-Identifier: MIT
#include <loamap/Choremes.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace loamap {

namespace {

constexpr double kPi = 3.14159265358979323846;

glm::dvec2 sectorDirection(int sector) {
    const double a = double(sector) * kChoremeSectorDeg * kPi / 180.0;
    return {std::cos(a), std::sin(a)};
}

// The lengths closest to `street` (relative least squares) whose legs along `sectors` sum to
// `span`; empty when no such lengths exist or one would not be positive.
std::vector<double> fitLengths(const std::vector<int> &sectors, const std::vector<double> &street,
                               glm::dvec2 span) {
    // L' = L + W D^T mu with W = diag(L^2); D W D^T mu = span - D L.
    glm::dmat2 m(0.0);
    glm::dvec2 sum(0.0);
    for (std::size_t k = 0; k < sectors.size(); ++k) {
        const glm::dvec2 d = sectorDirection(sectors[k]);
        const double w = street[k] * street[k];
        m += w * glm::outerProduct(d, d);
        sum += street[k] * d;
    }
    const glm::dvec2 rest = span - sum;
    glm::dvec2 mu(0.0);
    if (std::abs(glm::determinant(m)) > 1e-9 * std::max(1.0, m[0][0] * m[1][1])) {
        mu = glm::inverse(m) * rest;
    } else {
        // All legs parallel: only the part of the span along them can be met.
        const glm::dvec2 d = sectorDirection(sectors[0]);
        const double along = glm::dot(m * d, d);
        if (along <= 0.0 || glm::length(rest - glm::dot(rest, d) * d) > 1e-6) return {};
        mu = d * (glm::dot(rest, d) / along);
    }
    std::vector<double> out(sectors.size());
    for (std::size_t k = 0; k < sectors.size(); ++k) {
        out[k] = street[k] + street[k] * street[k] * glm::dot(sectorDirection(sectors[k]), mu);
        if (!(out[k] > 0.0)) return {};
    }
    return out;
}

double worstError(const std::vector<double> &drawn, const std::vector<double> &street) {
    if (drawn.empty()) return std::numeric_limits<double>::infinity();
    double worst = 0.0;
    for (std::size_t k = 0; k < drawn.size(); ++k)
        worst = std::max(worst, std::abs(drawn[k] - street[k]) / street[k]);
    return worst;
}

// The arc from the end of leg `in` into leg `out` at `corner`, tangent to both, over
// kChoremeJoinShare of the shorter leg on each side; appended to `line` (a straight corner
// or a U-turn: the corner itself).
void addJoin(std::vector<glm::dvec2> &line, glm::dvec2 corner, glm::dvec2 in, glm::dvec2 out,
             double shorterM) {
    const double cross = in.x * out.y - in.y * out.x, dot = glm::dot(in, out);
    const double turn = std::atan2(cross, dot); // left positive
    if (std::abs(turn) < 1e-6 || std::abs(std::abs(turn) - kPi) < 1e-6) {
        line.push_back(corner);
        return;
    }
    const double tangent = kChoremeJoinShare * shorterM;
    const double radius = tangent / std::tan(0.5 * std::abs(turn));
    const glm::dvec2 start = corner - tangent * in;
    const glm::dvec2 normal = turn > 0.0 ? glm::dvec2(-in.y, in.x) : glm::dvec2(in.y, -in.x);
    const glm::dvec2 centre = start + radius * normal;
    const int steps = std::max(2, int(std::ceil(std::abs(turn) / (10.0 * kPi / 180.0))));
    const glm::dvec2 from = start - centre;
    for (int i = 0; i <= steps; ++i) {
        const double a = turn * double(i) / double(steps);
        const double c = std::cos(a), s = std::sin(a);
        line.push_back(centre + glm::dvec2(c * from.x - s * from.y, s * from.x + c * from.y));
    }
}

} // namespace

ChoremeRoute choremeRoute(std::span<const glm::dvec2> p, std::span<const Maneuver> maneuvers) {
    ChoremeRoute out;
    if (p.size() < 2) return out;
    // The decision points, in order: the ends and every maneuver between them.
    std::vector<std::size_t> at{0};
    for (const Maneuver &m : maneuvers)
        if (m.point > at.back() && m.point + 1 < p.size()) at.push_back(m.point);
    at.push_back(p.size() - 1);
    std::vector<double> street;
    std::vector<int> sectors;
    std::vector<double> chordDeg;
    std::vector<std::size_t> kept{at[0]};
    for (std::size_t k = 0; k + 1 < at.size(); ++k) {
        double length = 0.0;
        for (std::size_t i = at[k]; i < at[k + 1]; ++i)
            length += glm::distance(p[i], p[i + 1]);
        const glm::dvec2 chord = p[at[k + 1]] - p[kept.back()];
        if (length < 1e-3 || glm::length(chord) < 1e-3) { // a point repeated: no leg
            if (!street.empty()) street.back() += length;
            continue;
        }
        const double deg = std::atan2(chord.y, chord.x) * 180.0 / kPi;
        street.push_back(length);
        chordDeg.push_back(deg);
        sectors.push_back(int(std::lround(deg / kChoremeSectorDeg)));
        kept.push_back(at[k + 1]);
    }
    if (street.empty()) return out;
    kept.back() = p.size() - 1;
    const glm::dvec2 span = p.back() - p.front();
    // Each leg may take the sector on the other side of its chord: one change at a time,
    // the one that most lowers the worst length error.
    std::vector<double> lengths = fitLengths(sectors, street, span);
    double worst = worstError(lengths, street);
    for (std::size_t round = 0; round < 2 * sectors.size(); ++round) {
        std::size_t bestLeg = sectors.size();
        double bestWorst = worst;
        for (std::size_t k = 0; k < sectors.size(); ++k) {
            const int other = double(sectors[k]) * kChoremeSectorDeg < chordDeg[k] ? sectors[k] + 1
                                                                                   : sectors[k] - 1;
            if (std::abs(double(other) * kChoremeSectorDeg - chordDeg[k]) > kChoremeSectorDeg)
                continue;
            std::vector<int> tried = sectors;
            tried[k] = other;
            const double e = worstError(fitLengths(tried, street, span), street);
            if (e < bestWorst - 1e-9) bestWorst = e, bestLeg = k;
        }
        if (bestLeg == sectors.size()) break;
        sectors[bestLeg] = double(sectors[bestLeg]) * kChoremeSectorDeg < chordDeg[bestLeg]
                               ? sectors[bestLeg] + 1
                               : sectors[bestLeg] - 1;
        lengths = fitLengths(sectors, street, span);
        worst = bestWorst;
    }
    const bool fitted = !lengths.empty();
    if (!fitted) lengths = street; // no fit: the street lengths, the end not met
    out.streetLengthM = street;
    out.legLengthM = lengths;
    out.worstLengthError = fitted ? worstError(lengths, street) : 1.0;
    out.routePoints = kept;
    out.cornersM.push_back(p.front());
    for (std::size_t k = 0; k < sectors.size(); ++k) {
        out.cornersM.push_back(out.cornersM.back() + lengths[k] * sectorDirection(sectors[k]));
        const double deg = std::fmod(double(sectors[k]) * kChoremeSectorDeg + 720.0, 360.0);
        out.legDirectionDeg.push_back(deg);
    }
    if (fitted) out.cornersM.back() = p.back(); // exact, not summed
    out.pointsM.push_back(out.cornersM.front());
    for (std::size_t k = 1; k + 1 < out.cornersM.size(); ++k)
        addJoin(out.pointsM, out.cornersM[k], sectorDirection(sectors[k - 1]),
                sectorDirection(sectors[k]), std::min(lengths[k - 1], lengths[k]));
    out.pointsM.push_back(out.cornersM.back());
    return out;
}

} // namespace loamap
