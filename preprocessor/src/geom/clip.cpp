// SPDX-License-Identifier: MIT
#include "geom/clip.h"

#include <algorithm>
#include <cmath>
#include <polyclipping/clipper.hpp>

namespace loamap::prep::clip {

namespace cl = ClipperLib;

namespace {

constexpr double kScale = 100.0; // centimetres: well inside Clipper's 2^62 range for cities
// Round joins approximated to 5 cm: smooth at street scale, few vertices.
constexpr double kArcTolerance = 0.05 * kScale;

cl::Path toPath(const Ring &r) {
    cl::Path p;
    p.reserve(r.size());
    for (const auto &v : r)
        p.emplace_back(cl::cInt(std::llround(v.x * kScale)), cl::cInt(std::llround(v.y * kScale)));
    return p;
}

Ring toRing(const cl::Path &p) {
    Ring r;
    r.reserve(p.size());
    for (const auto &v : p)
        r.emplace_back(double(v.X) / kScale, double(v.Y) / kScale);
    return r;
}

cl::Paths toPaths(const std::vector<Polygon> &polys) {
    cl::Paths out;
    for (const Polygon &p : polys) {
        out.push_back(toPath(p.outer));
        for (const Ring &h : p.holes)
            out.push_back(toPath(h));
    }
    return out;
}

void collect(const cl::PolyNode *node, std::vector<Polygon> &out) {
    for (const cl::PolyNode *outer : node->Childs) {
        if (outer->IsHole()) continue;
        Polygon p;
        p.outer = toRing(outer->Contour);
        if (signedArea(p.outer) < 0) std::reverse(p.outer.begin(), p.outer.end());
        for (const cl::PolyNode *hole : outer->Childs) {
            Ring h = toRing(hole->Contour);
            if (signedArea(h) > 0) std::reverse(h.begin(), h.end());
            p.holes.push_back(std::move(h));
            collect(hole, out); // islands inside holes
        }
        if (p.outer.size() >= 3) out.push_back(std::move(p));
    }
}

std::vector<Polygon> fromTree(const cl::PolyTree &tree) {
    std::vector<Polygon> out;
    collect(&tree, out);
    return out;
}

std::vector<Polygon> boolean(cl::ClipType type, const cl::Paths &a, const cl::Paths &b) {
    cl::Clipper c;
    c.AddPaths(a, cl::ptSubject, true);
    c.AddPaths(b, cl::ptClip, true);
    cl::PolyTree tree;
    c.Execute(type, tree, cl::pftNonZero, cl::pftNonZero);
    return fromTree(tree);
}

} // namespace

std::vector<Polygon> bufferLines(const std::vector<std::vector<glm::dvec2>> &lines,
                                 const std::vector<double> &halfWidthsM, double arcToleranceM) {
    // Group by width: one ClipperOffset per width, then one union of everything.
    std::map<long long, cl::Paths> byWidth;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        if (lines[i].size() < 2) continue;
        byWidth[std::llround(halfWidthsM[i] * kScale)].push_back(toPath(lines[i]));
    }
    cl::Paths all;
    for (auto &[w, paths] : byWidth) {
        cl::ClipperOffset o(2.0, std::max(kArcTolerance, arcToleranceM * kScale));
        o.AddPaths(paths, cl::jtRound, cl::etOpenRound);
        cl::Paths solution;
        o.Execute(solution, double(w));
        all.insert(all.end(), solution.begin(), solution.end());
    }
    return boolean(cl::ctUnion, all, {});
}

std::vector<Polygon> offset(const std::vector<Polygon> &polygons, double deltaM, bool round) {
    cl::ClipperOffset o(2.0, kArcTolerance);
    o.AddPaths(toPaths(polygons), round ? cl::jtRound : cl::jtMiter, cl::etClosedPolygon);
    cl::PolyTree tree;
    o.Execute(tree, deltaM * kScale);
    return fromTree(tree);
}

std::vector<Polygon> difference(const std::vector<Polygon> &a, const std::vector<Polygon> &b) {
    return boolean(cl::ctDifference, toPaths(a), toPaths(b));
}

std::vector<Polygon> intersection(const std::vector<Polygon> &a, const std::vector<Polygon> &b) {
    return boolean(cl::ctIntersection, toPaths(a), toPaths(b));
}

std::vector<Polygon> unite(const std::vector<Polygon> &a) {
    return boolean(cl::ctUnion, toPaths(a), {});
}

std::vector<Polygon> simplify(const std::vector<Polygon> &polygons, double toleranceM) {
    cl::Paths paths;
    const double minArea = toleranceM * toleranceM;
    for (const Polygon &p : polygons) {
        auto add = [&](const Ring &r) {
            Ring s = simplifyRing(r, toleranceM);
            if (s.size() >= 3 && std::abs(signedArea(s)) >= minArea) paths.push_back(toPath(s));
        };
        add(p.outer);
        for (const Ring &h : p.holes)
            add(h);
    }
    return boolean(cl::ctUnion, paths, {});
}

std::vector<Polygon> opening(const std::vector<Polygon> &a, double r) {
    // The opening of disjoint polygons is the union of their openings, and each lies inside
    // its polygon, so they stay disjoint: one polygon at a time keeps Clipper's scanbeams
    // narrow (one sweep over a whole city intersects every edge list with every other).
    std::vector<Polygon> out;
    for (const Polygon &p : a) {
        std::vector<Polygon> opened = offset(offset({p}, -r), r);
        out.insert(out.end(), std::make_move_iterator(opened.begin()),
                   std::make_move_iterator(opened.end()));
    }
    return out;
}

std::vector<Polygon> closing(const std::vector<Polygon> &a, double r) {
    return offset(offset(a, r, false), -r, false);
}

std::vector<std::vector<std::size_t>> closingGroups(const std::vector<std::array<double, 4>> &boxes,
                                                    double r) {
    const std::size_t n = boxes.size();
    // Union-find over a sweep in x: only boxes whose x ranges come within `reach` can join.
    const double reach = 4.0 * r + 0.1; // + 10 cm: Clipper's centimetre grid
    std::vector<std::size_t> parent(n);
    for (std::size_t i = 0; i < n; ++i)
        parent[i] = i;
    auto root = [&](std::size_t i) {
        while (parent[i] != i)
            i = parent[i] = parent[parent[i]];
        return i;
    };
    std::vector<std::size_t> byX(n);
    for (std::size_t i = 0; i < n; ++i)
        byX[i] = i;
    std::sort(byX.begin(), byX.end(), [&](std::size_t a, std::size_t b) {
        return boxes[a][0] < boxes[b][0] || (boxes[a][0] == boxes[b][0] && a < b);
    });
    std::vector<std::size_t> active; // boxes whose x range may still reach the next one
    for (const std::size_t i : byX) {
        const auto &b = boxes[i];
        std::size_t kept = 0;
        for (const std::size_t j : active) {
            const auto &a = boxes[j];
            if (a[2] + reach < b[0]) continue; // every later box starts further right
            active[kept++] = j;
            // Any two points of the boxes are at least the larger axis gap apart.
            const double gap = std::max({b[0] - a[2], a[0] - b[2], b[1] - a[3], a[1] - b[3]});
            if (gap <= reach) parent[root(i)] = root(j);
        }
        active.resize(kept);
        active.push_back(i);
    }
    std::vector<std::vector<std::size_t>> groups;
    constexpr std::size_t kNone = ~std::size_t(0);
    std::vector<std::size_t> groupOf(n, kNone);
    for (std::size_t i = 0; i < n; ++i) {
        std::size_t &g = groupOf[root(i)];
        if (g == kNone) g = groups.size(), groups.emplace_back();
        groups[g].push_back(i);
    }
    return groups;
}

namespace {

// Whether p is inside the first `sides` sides of the box, as the clip below tests them.
bool insideSides(glm::dvec2 p, const std::array<double, 4> &box, int sides) {
    return (sides < 1 || p.x >= box[0]) && (sides < 2 || p.y >= box[1]) &&
           (sides < 3 || p.x <= box[2]);
}

// The ring with the middle of every run that the clip below cannot see dropped, so that a box
// over a few of a coarse cell's thousands of vertices costs a scan, not four passes over all.
// A run (a chunk of consecutive vertices) strictly beyond side s of the box, with its first
// and last vertex inside the sides before s, gives the same output without its middle: the
// passes before s keep those two vertices and put only points beyond s between them (each a
// point between two beyond it, off the side by far more than rounding, `margin`); pass s drops
// every one of them and makes its crossings from the edges into the first and out of the last
// vertex, which are the same edges either way; the later passes get the same input.
} // namespace

Ring detail::withoutFarRuns(const Ring &ring, const std::array<double, 4> &box) {
    constexpr std::size_t kRun = 32;
    const std::size_t n = ring.size();
    if (n < 4 * kRun) return ring;
    const double margin =
        1e-9 *
        (1.0 + std::max({std::abs(box[0]), std::abs(box[1]), std::abs(box[2]), std::abs(box[3])}));
    Ring out;
    out.reserve(n / 4);
    for (std::size_t c = 0; c < n; c += kRun) {
        const std::size_t e = std::min(n, c + kRun);
        double lx = ring[c].x, ly = ring[c].y, hx = lx, hy = ly;
        for (std::size_t i = c + 1; i < e; ++i)
            lx = std::min(lx, ring[i].x), hx = std::max(hx, ring[i].x),
            ly = std::min(ly, ring[i].y), hy = std::max(hy, ring[i].y);
        const int side = hx < box[0] - margin   ? 0
                         : hy < box[1] - margin ? 1
                         : lx > box[2] + margin ? 2
                         : ly > box[3] + margin ? 3
                                                : -1;
        if (side >= 0 && e - c >= 3 && insideSides(ring[c], box, side) &&
            insideSides(ring[e - 1], box, side)) {
            out.push_back(ring[c]);
            out.push_back(ring[e - 1]);
        } else {
            out.insert(out.end(), ring.begin() + std::ptrdiff_t(c),
                       ring.begin() + std::ptrdiff_t(e));
        }
    }
    return out;
}

Ring detail::clipRingToBoxEveryVertex(Ring cur, const std::array<double, 4> &box) {
    Ring next;
    for (int side = 0; side < 4 && !cur.empty(); ++side) {
        auto inside = [&](glm::dvec2 p) {
            switch (side) {
            case 0:
                return p.x >= box[0];
            case 1:
                return p.y >= box[1];
            case 2:
                return p.x <= box[2];
            default:
                return p.y <= box[3];
            }
        };
        auto cross = [&](glm::dvec2 p, glm::dvec2 q) {
            const int axis = side % 2;
            const double edge = box[side];
            const double t = (edge - p[axis]) / (q[axis] - p[axis]);
            return p + (q - p) * t;
        };
        next.clear();
        for (std::size_t i = 0, n = cur.size(); i < n; ++i) {
            const glm::dvec2 p = cur[i], q = cur[(i + 1) % n];
            const bool pin = inside(p), qin = inside(q);
            if (pin) next.push_back(p);
            if (pin != qin) next.push_back(cross(p, q));
        }
        std::swap(cur, next);
    }
    return cur.size() >= 3 ? cur : Ring{};
}

namespace {

Ring clipRingToBox(const Ring &ring, const std::array<double, 4> &box) {
    return detail::clipRingToBoxEveryVertex(detail::withoutFarRuns(ring, box), box);
}

} // namespace

Polygon cutToBox(const Polygon &p, const std::array<double, 4> &box) {
    Polygon local;
    local.outer = clipRingToBox(p.outer, box);
    if (local.outer.empty()) return local;
    for (const Ring &h : p.holes)
        if (Ring r = clipRingToBox(h, box); !r.empty()) local.holes.push_back(std::move(r));
    return local;
}

double intersectionArea(const Polygon &a, const Polygon &b) {
    // Cut b down to a's neighbourhood first: cells can carry thousands of vertices, and
    // Clipper's sweep costs O(all vertices) per call.
    auto box = bounds(a);
    box = {box[0] - 1.0, box[1] - 1.0, box[2] + 1.0, box[3] + 1.0};
    const Polygon local = cutToBox(b, box);
    if (local.outer.empty()) return 0.0;
    double s = 0.0;
    for (const Polygon &p : intersection({a}, {local}))
        s += area(p);
    return s;
}

} // namespace loamap::prep::clip
