// SPDX-License-Identifier: MIT
// GCC 12 with the sanitizer flags reports -Wmaybe-uninitialized inside std::pair as inlined
// from CGAL/Epic_converter.h (a false positive in third-party code: the pair is fully built
// before use). The warning comes from the optimizer on inlined code, so a push/pop around the
// CGAL includes does not reach it; it is silenced for this one translation unit, which holds
// nothing but CGAL calls, before any header is read. -Werror stays on everywhere.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include "Cgal.h"

#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <cmath>
#include <list>
#include <map>

namespace loamap::prep::cgal {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

namespace {

std::vector<std::vector<std::uint32_t>> delaunayUnchecked(const std::vector<glm::dvec2> &points) {
    using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, K>;
    using Tds = CGAL::Triangulation_data_structure_2<Vb>;
    using Dt = CGAL::Delaunay_triangulation_2<K, Tds>;
    std::vector<std::pair<K::Point_2, std::uint32_t>> input;
    for (std::uint32_t i = 0; i < points.size(); ++i)
        input.emplace_back(K::Point_2(points[i].x, points[i].y), i);
    Dt dt(input.begin(), input.end());
    std::vector<std::vector<std::uint32_t>> out(points.size());
    std::map<std::pair<double, double>, std::uint32_t> firstAt;
    for (auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v) {
        auto c = dt.incident_vertices(v), done = c;
        if (c != nullptr) {
            do {
                if (!dt.is_infinite(c)) out[v->info()].push_back(c->info());
            } while (++c != done);
        }
        std::sort(out[v->info()].begin(), out[v->info()].end());
        firstAt[{v->point().x(), v->point().y()}] = v->info();
    }
    // Points dropped as duplicates take the neighbours of the kept copy.
    for (std::uint32_t i = 0; i < points.size(); ++i) {
        auto it = firstAt.find({points[i].x, points[i].y});
        if (it != firstAt.end() && it->second != i && out[i].empty()) out[i] = out[it->second];
    }
    return out;
}

std::vector<Polygon> arrangementUnchecked(const std::vector<std::vector<glm::dvec2>> &lines,
                                          const std::array<double, 4> &b) {
    using EK = CGAL::Exact_predicates_exact_constructions_kernel;
    using Traits = CGAL::Arr_segment_traits_2<EK>;
    using Arr = CGAL::Arrangement_2<Traits>;
    std::vector<Traits::Curve_2> segments;
    auto add = [&](glm::dvec2 p, glm::dvec2 q) {
        if (p == q) return;
        segments.emplace_back(EK::Point_2(p.x, p.y), EK::Point_2(q.x, q.y));
    };
    for (const auto &line : lines)
        for (std::size_t i = 0; i + 1 < line.size(); ++i)
            add(line[i], line[i + 1]);
    const glm::dvec2 c[4] = {{b[0], b[1]}, {b[2], b[1]}, {b[2], b[3]}, {b[0], b[3]}};
    for (int i = 0; i < 4; ++i)
        add(c[i], c[(i + 1) % 4]);
    Arr arr;
    CGAL::insert(arr, segments.begin(), segments.end()); // sweep: all intersections at once
    auto ring = [](Arr::Ccb_halfedge_const_circulator start) {
        Ring r;
        auto e = start;
        do {
            r.emplace_back(CGAL::to_double(e->source()->point().x()),
                           CGAL::to_double(e->source()->point().y()));
        } while (++e != start);
        return r;
    };
    std::vector<Polygon> out;
    for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f) {
        if (f->is_unbounded() || !f->has_outer_ccb()) continue;
        Polygon p;
        p.outer = ring(f->outer_ccb());
        const glm::dvec2 probe = centroid(p);
        if (probe.x < b[0] || probe.x > b[2] || probe.y < b[1] || probe.y > b[3])
            continue; // outside the box
        if (signedArea(p.outer) < 0) std::reverse(p.outer.begin(), p.outer.end());
        for (auto h = f->inner_ccbs_begin(); h != f->inner_ccbs_end(); ++h) {
            Ring r = ring(*h);
            if (signedArea(r) > 0) std::reverse(r.begin(), r.end());
            p.holes.push_back(std::move(r));
        }
        out.push_back(std::move(p));
    }
    return out;
}

struct FaceInfo {
    int nesting = -1;
    bool inside() const { return nesting % 2 == 1; }
};
using Vb2 = CGAL::Triangulation_vertex_base_2<K>;
using Fbi = CGAL::Triangulation_face_base_with_info_2<FaceInfo, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K, Fbi>;
using Tds2 = CGAL::Triangulation_data_structure_2<Vb2, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds2, CGAL::Exact_predicates_tag>;

// Flood fill of nesting levels across constrained edges (the CGAL polygon-triangulation recipe).
void markDomains(Cdt &cdt) {
    std::list<Cdt::Edge> border;
    auto flood = [&](Cdt::Face_handle start, int level) {
        std::list<Cdt::Face_handle> queue{start};
        while (!queue.empty()) {
            Cdt::Face_handle f = queue.front();
            queue.pop_front();
            if (f->info().nesting != -1) continue;
            f->info().nesting = level;
            for (int i = 0; i < 3; ++i) {
                Cdt::Edge e(f, i);
                Cdt::Face_handle n = f->neighbor(i);
                if (n->info().nesting == -1) {
                    if (cdt.is_constrained(e))
                        border.push_back(e);
                    else
                        queue.push_back(n);
                }
            }
        }
    };
    flood(cdt.infinite_face(), 0);
    while (!border.empty()) {
        Cdt::Edge e = border.front();
        border.pop_front();
        Cdt::Face_handle n = e.first->neighbor(e.second);
        if (n->info().nesting == -1) flood(n, e.first->info().nesting + 1);
    }
}

void insertRing(Cdt &cdt, const Ring &ring) {
    if (ring.size() < 3) return;
    std::vector<Cdt::Vertex_handle> vs;
    for (const auto &p : ring)
        vs.push_back(cdt.insert(K::Point_2(p.x, p.y)));
    for (std::size_t i = 0; i < vs.size(); ++i) {
        auto a = vs[i], b = vs[(i + 1) % vs.size()];
        if (a != b) cdt.insert_constraint(a, b);
    }
}

std::vector<std::array<glm::dvec2, 3>> triangulateUnchecked(const Polygon &polygon) {
    Cdt cdt;
    insertRing(cdt, polygon.outer);
    for (const Ring &h : polygon.holes)
        insertRing(cdt, h);
    // Collinear or repeated points leave a 0- or 1-dimensional triangulation without faces;
    // walking its domains would follow invalid neighbours (a segfault, found by a test).
    if (cdt.dimension() < 2) return {};
    markDomains(cdt);
    std::vector<std::array<glm::dvec2, 3>> out;
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
        if (!f->info().inside()) continue;
        std::array<glm::dvec2, 3> t;
        for (int i = 0; i < 3; ++i)
            t[i] = glm::dvec2(f->vertex(i)->point().x(), f->vertex(i)->point().y());
        out.push_back(t); // CGAL faces are counter-clockwise
    }
    return out;
}

// CGAL reports broken preconditions and failed assertions by throwing (CGAL::Failure_exception,
// a std::logic_error); std::bad_alloc may come from any of them. Exceptions stop here.
template <typename F> auto guarded(std::string_view what, F &&f) -> Result<decltype(f())> {
    try {
        return f();
    } catch (const std::exception &e) {
        return fail(ErrorCode::Internal, std::string(what) + ": CGAL failed: " + e.what());
    } catch (...) {
        return fail(ErrorCode::Internal, std::string(what) + ": CGAL failed");
    }
}

bool finite(const std::vector<glm::dvec2> &pts) {
    for (const glm::dvec2 &p : pts)
        if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
    return true;
}

// Non-finite coordinates are refused before CGAL sees them: its filtered predicates trap on
// them (SIGFPE, seen with a NaN vertex), which no handler can turn into an error.
Result<void> checkFinite(std::string_view what, const std::vector<glm::dvec2> &pts) {
    if (finite(pts)) return {};
    return fail(ErrorCode::BadFormat, std::string(what) + ": non-finite coordinate");
}

} // namespace

Result<std::vector<std::vector<std::uint32_t>>>
delaunayNeighbours(const std::vector<glm::dvec2> &points, std::string_view what) {
    if (auto ok = checkFinite(what, points); !ok) return tl::unexpected(ok.error());
    return guarded(what, [&] { return delaunayUnchecked(points); });
}

Result<std::vector<Polygon>> arrangementFaces(const std::vector<std::vector<glm::dvec2>> &lines,
                                              const std::array<double, 4> &boxM,
                                              std::string_view what) {
    for (const auto &line : lines)
        if (auto ok = checkFinite(what, line); !ok) return tl::unexpected(ok.error());
    if (auto ok = checkFinite(what, {{boxM[0], boxM[1]}, {boxM[2], boxM[3]}}); !ok)
        return tl::unexpected(ok.error());
    return guarded(what, [&] { return arrangementUnchecked(lines, boxM); });
}

Result<std::vector<std::array<glm::dvec2, 3>>> triangulate(const Polygon &polygon,
                                                           std::string_view what) {
    if (auto ok = checkFinite(what, polygon.outer); !ok) return tl::unexpected(ok.error());
    for (const Ring &h : polygon.holes)
        if (auto ok = checkFinite(what, h); !ok) return tl::unexpected(ok.error());
    return guarded(what, [&] { return triangulateUnchecked(polygon); });
}

} // namespace loamap::prep::cgal
