// SPDX-License-Identifier: MIT
#include "io/SurfaceMesh.h"

#include "cgal/Cgal.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

namespace loamap::prep {

namespace {

// Newell's normal of a ring (not normalized; its length is twice the ring's area).
glm::dvec3 newell(std::span<const glm::dvec3> v, const std::vector<std::uint32_t> &ring) {
    glm::dvec3 n(0.0);
    for (std::size_t i = 0; i < ring.size(); ++i) {
        const glm::dvec3 &a = v[ring[i]], &b = v[ring[(i + 1) % ring.size()]];
        n.x += (a.y - b.y) * (a.z + b.z);
        n.y += (a.z - b.z) * (a.x + b.x);
        n.z += (a.x - b.x) * (a.y + b.y);
    }
    return n;
}

struct Triangulated {
    std::vector<std::array<std::uint32_t, 3>> triangles; ///< vertex indices, along `normal`
    glm::dvec3 normal{0.0};                              ///< unit
};

// One surface in the plane it lies in: the axis the normal points along most is dropped, the
// rings triangulated in the other two, the corners found back by their projected position.
std::optional<Triangulated> triangulateSurface(std::span<const glm::dvec3> v,
                                               const SurfaceRings &given, bool &nonPlanar) {
    // Repeated vertices (a ring closed by its first vertex, a vertex written twice: common in
    // real files) are dropped first; a ring left with fewer than 3 is dropped (an outer one
    // leaves no surface).
    SurfaceRings rings;
    for (const auto &r : given) {
        std::vector<std::uint32_t> ring;
        for (std::uint32_t i : r)
            if (ring.empty() || v[i] != v[ring.back()]) ring.push_back(i);
        while (ring.size() > 1 && v[ring.back()] == v[ring.front()])
            ring.pop_back();
        if (ring.size() >= 3)
            rings.push_back(std::move(ring));
        else if (rings.empty())
            return std::nullopt;
    }
    const glm::dvec3 n = newell(v, rings[0]);
    const double len = glm::length(n);
    if (!(len > 1e-6)) return std::nullopt; // no area: a line or a point
    Triangulated out;
    out.normal = n / len;
    double offset = 0.0;
    for (std::uint32_t i : rings[0])
        offset += glm::dot(out.normal, v[i]) / double(rings[0].size());
    nonPlanar = false;
    for (const auto &r : rings)
        for (std::uint32_t i : r)
            nonPlanar =
                nonPlanar || std::abs(glm::dot(out.normal, v[i]) - offset) > kPlanarToleranceM;
    const glm::dvec3 an = glm::abs(out.normal);
    const int drop = an.x >= an.y && an.x >= an.z ? 0 : an.y >= an.z ? 1 : 2;
    const int ax = drop == 0 ? 1 : 0, ay = drop == 2 ? 1 : 2;
    std::map<std::pair<double, double>, std::uint32_t> back;
    Polygon poly;
    for (std::size_t k = 0; k < rings.size(); ++k) {
        Ring ring;
        for (std::uint32_t i : rings[k]) {
            ring.emplace_back(v[i][ax], v[i][ay]);
            back.emplace(std::pair(v[i][ax], v[i][ay]), i);
        }
        (k == 0 ? poly.outer : poly.holes.emplace_back()) = std::move(ring);
    }
    auto tris = cgal::triangulate(poly, "surface");
    if (!tris || tris->empty()) return std::nullopt;
    double covered = 0.0;
    for (const auto &t : *tris) {
        std::array<std::uint32_t, 3> idx{};
        for (int c = 0; c < 3; ++c) {
            auto it = back.find({t[std::size_t(c)].x, t[std::size_t(c)].y});
            if (it == back.end())
                return std::nullopt; // a crossing CGAL had to add: self-intersecting
            idx[std::size_t(c)] = it->second;
        }
        const glm::dvec3 tn = glm::cross(v[idx[1]] - v[idx[0]], v[idx[2]] - v[idx[0]]);
        if (glm::dot(tn, out.normal) < 0.0) std::swap(idx[1], idx[2]);
        covered += std::abs((t[1].x - t[0].x) * (t[2].y - t[0].y) -
                            (t[2].x - t[0].x) * (t[1].y - t[0].y)) *
                   0.5;
        out.triangles.push_back(idx);
    }
    // Rings that cross themselves triangulate to more or less than their area.
    double expected = std::abs(signedArea(poly.outer));
    for (const Ring &h : poly.holes)
        expected -= std::abs(signedArea(h));
    if (std::abs(covered - expected) > 1e-3 * std::max(expected, 1.0)) return std::nullopt;
    return out;
}

} // namespace

std::shared_ptr<ModelMesh> meshOfSurfaces(std::span<const glm::dvec3> v,
                                          const std::vector<std::vector<SurfaceRings>> &parts,
                                          double groundZ, SurfaceMeshStats &stats) {
    auto mesh = std::make_shared<ModelMesh>();
    for (const auto &part : parts) {
        std::vector<Triangulated> surfaces;
        glm::dvec3 lo(1e300), hi(-1e300);
        for (const SurfaceRings &s : part)
            for (const auto &r : s)
                for (std::uint32_t i : r)
                    lo = glm::min(lo, v[i]), hi = glm::max(hi, v[i]);
        for (const SurfaceRings &s : part) {
            if (s.empty() || s[0].size() < 3) continue;
            bool bent = false;
            auto t = triangulateSurface(v, s, bent);
            if (!t) {
                stats.failed++;
                continue;
            }
            stats.nonPlanar += bent ? 1 : 0;
            surfaces.push_back(std::move(*t));
        }
        if (surfaces.empty()) continue;
        // Outward when the volume about the lowest centre is positive; a missing floor lies in
        // that point's plane and adds nothing.
        const glm::dvec3 o(0.5 * (lo.x + hi.x), 0.5 * (lo.y + hi.y), lo.z);
        double volume = 0.0;
        for (const Triangulated &s : surfaces)
            for (const auto &t : s.triangles)
                volume += glm::dot(v[t[0]] - o, glm::cross(v[t[1]] - o, v[t[2]] - o));
        const bool flip = volume < 0.0;
        for (Triangulated &s : surfaces) {
            const glm::dvec3 n = flip ? -s.normal : s.normal;
            bool floor = n.z < -0.99;
            for (const auto &t : s.triangles)
                for (std::uint32_t i : t)
                    floor = floor && v[i].z - lo.z < 0.05;
            if (floor) continue;
            std::map<std::uint32_t, std::uint32_t> local; // flat shading: own copies
            for (auto t : s.triangles) {
                if (flip) std::swap(t[1], t[2]);
                for (std::uint32_t i : t) {
                    auto [it, added] = local.try_emplace(i, std::uint32_t(mesh->positions.size()));
                    if (added) {
                        mesh->positions.emplace_back(v[i].x, v[i].y, v[i].z - groundZ);
                        mesh->normals.emplace_back(n);
                    }
                    mesh->indices.push_back(it->second);
                }
            }
        }
    }
    if (mesh->indices.empty()) return nullptr;
    return mesh;
}

std::shared_ptr<ModelMesh> meshOver(const ModelMesh &mesh, const Polygon &footprint,
                                    double marginM) {
    auto near = [&](glm::dvec2 p) {
        if (contains(footprint, p)) return true;
        const Ring &r = footprint.outer;
        for (std::size_t i = 0; i < r.size(); ++i) {
            const glm::dvec2 a = r[i], b = r[(i + 1) % r.size()], ab = b - a;
            const double t =
                std::clamp(glm::dot(p - a, ab) / std::max(glm::dot(ab, ab), 1e-12), 0.0, 1.0);
            if (glm::length(p - (a + t * ab)) <= marginM) return true;
        }
        return false;
    };
    auto out = std::make_shared<ModelMesh>();
    std::map<std::uint32_t, std::uint32_t> remap;
    for (std::size_t k = 0; k + 2 < mesh.indices.size(); k += 3) {
        glm::dvec2 c(0.0);
        for (int j = 0; j < 3; ++j)
            c += glm::dvec2(mesh.positions[mesh.indices[k + std::size_t(j)]]) / 3.0;
        if (!near(c)) continue;
        for (int j = 0; j < 3; ++j) {
            const std::uint32_t i = mesh.indices[k + std::size_t(j)];
            auto [it, added] = remap.try_emplace(i, std::uint32_t(out->positions.size()));
            if (added) {
                out->positions.push_back(mesh.positions[i]);
                out->normals.push_back(mesh.normals[i]);
            }
            out->indices.push_back(it->second);
        }
    }
    if (out->indices.empty()) return nullptr;
    return out;
}

} // namespace loamap::prep
