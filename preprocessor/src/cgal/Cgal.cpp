// SPDX-License-Identifier: MIT
#include "Cgal.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <list>
#include <map>

namespace loamap::prep::cgal {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

std::vector<std::vector<std::uint32_t>> delaunayNeighbours(const std::vector<glm::dvec2>& points) {
    using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, K>;
    using Tds = CGAL::Triangulation_data_structure_2<Vb>;
    using Dt = CGAL::Delaunay_triangulation_2<K, Tds>;
    std::vector<std::pair<K::Point_2, std::uint32_t>> input;
    for (std::uint32_t i = 0; i < points.size(); ++i) input.emplace_back(K::Point_2(points[i].x, points[i].y), i);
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

namespace {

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
void markDomains(Cdt& cdt) {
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
                    if (cdt.is_constrained(e)) border.push_back(e);
                    else queue.push_back(n);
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

void insertRing(Cdt& cdt, const Ring& ring) {
    if (ring.size() < 3) return;
    std::vector<Cdt::Vertex_handle> vs;
    for (const auto& p : ring) vs.push_back(cdt.insert(K::Point_2(p.x, p.y)));
    for (std::size_t i = 0; i < vs.size(); ++i) {
        auto a = vs[i], b = vs[(i + 1) % vs.size()];
        if (a != b) cdt.insert_constraint(a, b);
    }
}

} // namespace

std::vector<std::array<glm::dvec2, 3>> triangulate(const Polygon& polygon) {
    Cdt cdt;
    insertRing(cdt, polygon.outer);
    for (const Ring& h : polygon.holes) insertRing(cdt, h);
    markDomains(cdt);
    std::vector<std::array<glm::dvec2, 3>> out;
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
        if (!f->info().inside()) continue;
        std::array<glm::dvec2, 3> t;
        for (int i = 0; i < 3; ++i) t[i] = glm::dvec2(f->vertex(i)->point().x(), f->vertex(i)->point().y());
        out.push_back(t); // CGAL faces are counter-clockwise
    }
    return out;
}

} // namespace loamap::prep::cgal
