// SPDX-License-Identifier: MIT
// Caged displacement (beyond thesis 4.6.1, which names the displacement its weakest point): an
// enlarged landmark stays in the free space of its cell at the LOA shown where it stands. The
// barriers are the pack's roads of that LOA (each network road over the LOAs that draw it,
// widened by its class's half width) and the route's streets at every LOA; the landmark is
// their circle of radius scale x r about its displaced centre. Pure (no GL).
#pragma once

#include <loamap/Landmarks.h>
#include <loamap/pack/Manifest.h>

#include <glm/glm.hpp>

#include <cstdint>
#include <functional>
#include <span>
#include <unordered_map>
#include <vector>

namespace loamap {

/** The half width (m) a road of each network class (0..5) is taken to have: loamap-pack's
 *  default `--half-widths`. */
inline constexpr float kCageRoadHalfWidthM[6] = {2.0f, 4.0f, 5.0f, 6.0f, 8.0f, 12.0f};
/** The half width kept free along the route's streets. */
inline constexpr float kCageRouteHalfWidthM = 6.0f;
/** A barrier's LOA span that holds at every LOA (the route). */
inline constexpr std::uint8_t kCageEveryLoa = 0xFE;

class LandmarkCages {
  public:
    explicit LandmarkCages(const pack::RoadNetwork &network);
    /** The route's streets, kept free at every LOA (empty: none). */
    void setRoute(std::span<const glm::dvec2> pointsM);

    /** How far the circle of radius 0 at `p` is from the nearest barrier of LOA `loa` (its
     *  edge: centre-line distance minus half width; negative on a road), looking no farther
     *  than `reachM`; `reachM` when none is nearer. */
    float clearance(glm::vec2 p, std::uint32_t loa, float reachM) const;

    /** Keeps each landmark's circle (centre + offset, scale x radius) clear of the barriers of
     *  the LOA `shownLoa` gives for it. Its anchor is its place, or that place pushed out of
     *  the barriers (a few steps along their normals, at most s r) where that leaves more
     *  room; its scale drops to what fits there (never below 1; at 1 it is not displaced);
     *  where the repulsion moved it is drawn back towards the anchor until it fits. */
    void confine(std::vector<LandmarkState> &active,
                 const std::function<std::uint32_t(const LandmarkState &)> &shownLoa) const;

    /** confine() for a frame: the LOA shown where a landmark stands is `loaAt(d)` of its
     *  place's distance from `eyeEnu` (its undisplaced centre at height `groundZ`, so that
     *  the cap does not depend on the displacement). Keeps this object. */
    std::function<void(std::vector<LandmarkState> &)>
    confiner(glm::dvec3 eyeEnu, double groundZ, std::function<std::uint32_t(float)> loaAt) const;

  private:
    struct Segment {
        glm::vec2 a, b;
        float halfWidthM;
        std::uint8_t firstLoa, lastLoa;
    };
    void add(const Segment &s);
    glm::vec2 pushedOut(glm::vec2 home, float radius, std::uint32_t loa) const;
    template <typename F> void near(glm::vec2 p, float reachM, F &&f) const;

    std::vector<Segment> mSegments;
    std::size_t mRoadSegments = 0; // the network's; the route's follow
    std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> mGrid;
    // Which segments a query has visited (the render thread's scratch; a wrap re-zeroes).
    mutable std::vector<std::uint32_t> mStamps;
    mutable std::uint32_t mStamp = 0;
};

} // namespace loamap
