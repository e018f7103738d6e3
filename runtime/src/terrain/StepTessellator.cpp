// SPDX-License-Identifier: MIT
#include <loamap/Isocontours.h>
#include <loamap/Parallel.h>

#include <algorithm>
#include <cmath>
#include <future>
#include <set>
#include <tuple>

namespace loamap {

double Isovalues::quantize(double z) const {
    return baseM + std::floor((z - baseM) / stepM) * stepM;
}

Isovalues isovaluesForLevels(double minM, double maxM, int levels) {
    Isovalues iso;
    iso.baseM = minM;
    iso.stepM = std::max(1e-3, (maxM - minM) / std::max(1, levels));
    return iso;
}

namespace {

struct Builder {
    std::span<const glm::vec3> p;
    std::span<const glm::vec3> normals; // may be empty: face normals then
    const Isovalues &iso;
    SteppedMesh out;
    glm::vec3 face{0, 0, 1};

    glm::vec3 normalAt(std::uint32_t i) const { return normals.empty() ? face : normals[i]; }
    glm::vec3 crossingNormal(std::uint32_t a, std::uint32_t b, double l) const {
        if (normals.empty()) return face;
        if (a > b) std::swap(a, b);
        const double dz = double(p[b].z) - p[a].z;
        const float t = float(dz != 0.0 ? std::clamp((l - p[a].z) / dz, 1e-3, 1.0 - 1e-3) : 0.5);
        return glm::normalize(glm::mix(normals[a], normals[b], t));
    }

    // The point where edge (a, b) meets height l, computed from the lower-indexed vertex so
    // both triangles sharing the edge get the same bits. A vertex exactly on the isovalue
    // counts as above it (symbolic perturbation); to keep that topology in the geometry too,
    // the crossing stays a hair (1e-3 of the edge) off the vertex. Otherwise two isoline
    // strands touching at such a vertex would share one vertical wall edge four ways.
    glm::vec3 crossing(std::uint32_t a, std::uint32_t b, double l) const {
        if (a > b) std::swap(a, b);
        const glm::dvec3 pa(p[a]), pb(p[b]);
        const double dz = pb.z - pa.z;
        constexpr double kOff = 1e-3;
        const double t = dz != 0.0 ? std::clamp((l - pa.z) / dz, kOff, 1.0 - kOff) : 0.5;
        const glm::dvec3 q = pa + (pb - pa) * t;
        return glm::vec3(float(q.x), float(q.y), float(l));
    }

    static bool above(double z, double l) { return z >= l; } // on the isovalue counts as above

    void emitTriangle(const StepVertex &a, const StepVertex &b, const StepVertex &c) {
        const auto base = static_cast<std::uint32_t>(out.vertices.size());
        out.vertices.push_back(a);
        out.vertices.push_back(b);
        out.vertices.push_back(c);
        for (std::uint32_t i = 0; i < 3; ++i)
            out.indices.push_back(base + i);
    }

    void triangle(std::uint32_t i0, std::uint32_t i1, std::uint32_t i2) {
        const std::uint32_t v[3] = {i0, i1, i2};
        const glm::vec3 P[3] = {p[i0], p[i1], p[i2]};
        // Counter-clockwise from above, so treads face up (degenerate triangles add nothing).
        const double orient = double(P[1].x - P[0].x) * (P[2].y - P[0].y) -
                              double(P[1].y - P[0].y) * (P[2].x - P[0].x);
        if (orient == 0.0) return;
        face = glm::normalize(glm::cross(P[1] - P[0], P[2] - P[0]));
        if (face.z < 0.0f) face = -face;
        const std::uint32_t *tri = v;
        std::uint32_t flipped[3] = {i0, i2, i1};
        if (orient < 0.0) tri = flipped;
        const double z[3] = {p[tri[0]].z, p[tri[1]].z, p[tri[2]].z};
        const double zmin = std::min({z[0], z[1], z[2]}), zmax = std::max({z[0], z[1], z[2]});
        const double s = iso.stepM;
        const long long k0 = std::llround(std::floor((zmin - iso.baseM) / s));
        const long long k1 = std::llround(std::floor((zmax - iso.baseM) / s));
        // Treads: band [l, l + s) of every level from q(zmin) to q(zmax).
        for (long long k = k0; k <= k1; ++k) {
            // Every isovalue comes from the same expression base + k s, so the same level gives
            // the same bits in a tread, its neighbour band and the wall between them.
            const double lo = iso.baseM + double(k) * s, hi = iso.baseM + double(k + 1) * s;
            StepVertex poly[8];
            int n = 0;
            auto push = [&](glm::vec3 pos, glm::vec3 smooth) {
                if (n > 0 && poly[n - 1].positionEnu.x == pos.x &&
                    poly[n - 1].positionEnu.y == pos.y)
                    return;
                poly[n++] = StepVertex{pos, float(lo), glm::vec3(0, 0, 1), smooth};
            };
            for (int e = 0; e < 3; ++e) {
                const int a = e, b = (e + 1) % 3;
                if (above(z[a], lo) && !above(z[a], hi)) push(p[tri[a]], normalAt(tri[a]));
                // Crossings of lo and hi on a -> b, in the order met from a.
                double ts[2];
                double ls[2];
                int m = 0;
                for (double l : {lo, hi}) {
                    if (above(z[a], l) != above(z[b], l)) {
                        ts[m] = (l - z[a]) / (z[b] - z[a]);
                        ls[m++] = l;
                    }
                }
                if (m == 2 && ts[1] < ts[0]) std::swap(ts[0], ts[1]), std::swap(ls[0], ls[1]);
                for (int q = 0; q < m; ++q)
                    push(crossing(tri[a], tri[b], ls[q]), crossingNormal(tri[a], tri[b], ls[q]));
            }
            if (n > 1 && poly[0].positionEnu.x == poly[n - 1].positionEnu.x &&
                poly[0].positionEnu.y == poly[n - 1].positionEnu.y)
                --n;
            if (n < 3) continue;
            for (int q = 1; q + 1 < n; ++q) {
                // Skip slivers of zero area (collinear points along an edge).
                const glm::vec3 &A = poly[0].positionEnu, &B = poly[q].positionEnu,
                                &C = poly[q + 1].positionEnu;
                const double area =
                    double(B.x - A.x) * (C.y - A.y) - double(B.y - A.y) * (C.x - A.x);
                if (area == 0.0) continue;
                emitTriangle(poly[0], poly[q], poly[q + 1]);
                out.treadTriangles++;
            }
        }
        // Walls: every isoline l with zmin < l <= zmax crosses two edges.
        for (long long k = k0 + 1; k <= k1; ++k) {
            const double l = iso.baseM + double(k) * s;
            glm::vec3 pts[2];
            glm::vec3 sm[2];
            int m = 0;
            int lowEdge = -1;
            for (int e = 0; e < 3 && m < 2; ++e) {
                const int a = e, b = (e + 1) % 3;
                if (above(z[a], l) != above(z[b], l)) {
                    sm[m] = crossingNormal(tri[a], tri[b], l);
                    pts[m++] = crossing(tri[a], tri[b], l);
                    if (lowEdge < 0) lowEdge = above(z[a], l) ? b : a;
                }
            }
            if (m < 2 || (pts[0].x == pts[1].x && pts[0].y == pts[1].y)) continue;
            // Face the wall towards the lower side (the vertex below the isoline).
            glm::vec3 a = pts[0], b = pts[1];
            glm::vec3 sa = sm[0], sb = sm[1];
            const glm::vec2 dir(b.x - a.x, b.y - a.y);
            glm::vec2 nrm = glm::normalize(glm::vec2(dir.y, -dir.x));
            const glm::vec3 low = p[tri[lowEdge]];
            if (glm::dot(nrm, glm::vec2(low.x - a.x, low.y - a.y)) < 0.0f) {
                std::swap(a, b);
                std::swap(sa, sb);
                nrm = -nrm;
            }
            const float qLow = float(iso.baseM + double(k - 1) * s), qHigh = float(l);
            const glm::vec3 n3(nrm, 0.0f);
            // Quad a-b at the bottom, b-a at the top; wound so its front faces `nrm`.
            const StepVertex a0{a, qLow, n3, sa}, b0{b, qLow, n3, sb}, b1{b, qHigh, n3, sb},
                a1{a, qHigh, n3, sa};
            emitTriangle(a0, b0, b1);
            emitTriangle(a0, b1, a1);
            out.wallTriangles += 2;
        }
    }
};

} // namespace

SteppedMesh tessellateSteps(std::span<const glm::vec3> positions,
                            std::span<const std::uint32_t> indices, const Isovalues &iso,
                            int threads, std::span<const glm::vec3> normals) {
    if (!normals.empty() && normals.size() != positions.size()) normals = {};
    const std::size_t triangles = indices.size() / 3;
    const std::size_t parts = std::clamp<std::size_t>(std::size_t(std::max(threads, 1)), 1,
                                                      std::max<std::size_t>(1, triangles / 4096));
    auto run = [&](std::size_t begin, std::size_t end) {
        Builder b{positions, normals, iso, {}};
        for (std::size_t t = begin; t < end; ++t) {
            const std::uint32_t i0 = indices[t * 3], i1 = indices[t * 3 + 1],
                                i2 = indices[t * 3 + 2];
            if (i0 >= positions.size() || i1 >= positions.size() || i2 >= positions.size())
                continue;
            b.triangle(i0, i1, i2);
        }
        return std::move(b.out);
    };
    if (parts == 1) return run(0, triangles);
    std::vector<SteppedMesh> pieces(parts);
    parallelFor(parts, int(parts), [&](std::size_t k) {
        pieces[k] = run(triangles * k / parts, triangles * (k + 1) / parts);
    });
    SteppedMesh all;
    for (SteppedMesh &m : pieces) {
        const auto base = static_cast<std::uint32_t>(all.vertices.size());
        all.vertices.insert(all.vertices.end(), m.vertices.begin(), m.vertices.end());
        for (auto i : m.indices)
            all.indices.push_back(base + i);
        all.treadTriangles += m.treadTriangles;
        all.wallTriangles += m.wallTriangles;
    }
    return all;
}

std::vector<ContourAnchor> indexContourAnchors(std::span<const glm::vec3> pos,
                                               std::span<const std::uint32_t> idx,
                                               const Isovalues &iso, int indexEvery,
                                               double spacingM) {
    std::vector<ContourAnchor> out;
    if (indexEvery <= 0 || !(iso.stepM > 0.0) || !(spacingM > 0.0)) return out;
    const double every = iso.stepM * indexEvery;
    std::set<std::tuple<long, long, long>> taken; // (value, cell x, cell y)
    for (std::size_t t = 0; t + 2 < idx.size(); t += 3) {
        if (idx[t] >= pos.size() || idx[t + 1] >= pos.size() || idx[t + 2] >= pos.size()) continue;
        const glm::vec3 v[3] = {pos[idx[t]], pos[idx[t + 1]], pos[idx[t + 2]]};
        const double lo = std::min({v[0].z, v[1].z, v[2].z}),
                     hi = std::max({v[0].z, v[1].z, v[2].z});
        for (double k = std::ceil((lo - iso.baseM) / every); iso.baseM + k * every < hi; ++k) {
            const double value = iso.baseM + k * every;
            if (value <= lo) continue;
            // The isoline crosses two of the triangle's edges: its piece's midpoint.
            glm::dvec2 ends[2];
            int n = 0;
            for (int e = 0; e < 3 && n < 2; ++e) {
                const glm::vec3 a = v[e], b = v[(e + 1) % 3];
                if ((a.z < value) == (b.z < value)) continue;
                const double f = (value - a.z) / (double(b.z) - a.z);
                ends[n++] = glm::dvec2(a.x + f * (b.x - a.x), a.y + f * (b.y - a.y));
            }
            if (n < 2) continue;
            const glm::dvec2 m = 0.5 * (ends[0] + ends[1]);
            const auto key =
                std::make_tuple(long(std::lround(value * 100.0)), long(std::floor(m.x / spacingM)),
                                long(std::floor(m.y / spacingM)));
            if (!taken.insert(key).second) continue;
            out.push_back({glm::vec3(float(m.x), float(m.y), float(value)), float(value)});
        }
    }
    return out;
}

} // namespace loamap
