// SPDX-License-Identifier: MIT
#include "render/RendererProbe.h"

#include "view/ViewAnimation.h"

#include <algorithm>
#include <cmath>

namespace loamap {

namespace {

// Entry height of the ray through `px` into the box, or none when it misses.
std::optional<double> rayBoxHeight(const Camera &c, glm::dvec2 px, glm::ivec2 vp, glm::dvec3 lo,
                                   glm::dvec3 hi) {
    const auto far = rayOnPlane(c, px, vp, lo.z);
    if (!far) return std::nullopt;
    const glm::dvec3 o = c.eyeEnu, d = *far - c.eyeEnu;
    double t0 = 0.0, t1 = 1.0;
    for (int a = 0; a < 3; ++a) {
        if (std::abs(d[a]) < 1e-12) {
            if (o[a] < lo[a] || o[a] > hi[a]) return std::nullopt;
            continue;
        }
        double ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
        if (t0 > t1) return std::nullopt;
    }
    return o.z + d.z * t0;
}

class RendererProbe final : public ViewProbe {
  public:
    RendererProbe(MapRenderer &map, const LandmarkFrame &landmarks,
                  std::function<std::array<double, 4>()> dataBounds)
        : mMap(&map), mLandmarks(&landmarks), mDataBounds(std::move(dataBounds)) {}

    glm::dvec3 toScreen(const Camera &c, glm::dvec3 p, glm::ivec2 vp) const override {
        return c.projectToPixel(bendPoint(targetBend(c, mMap->options().view, mDataBounds()), p),
                                vp.x, vp.y);
    }

    std::optional<glm::dvec3> surfaceAt(const Camera &c, glm::dvec2 px,
                                        glm::ivec2 vp) const override {
        const Camera saved = mMap->camera();
        mMap->setCamera(c);
        const Hit under = mMap->hit(int(px.x), int(px.y), vp.x, vp.y);
        mMap->setCamera(saved);
        double z = groundUnder(c, px, vp);
        if (const auto box =
                under.kind == HitKind::Feature ? boxOf(under.id, under.pack) : std::nullopt) {
            const auto hit = rayBoxHeight(c, px, vp, box->first, box->second);
            z = hit ? *hit : 0.5 * (box->first.z + box->second.z);
        }
        return solveOnPlane(*this, c, px, vp, z);
    }

  private:
    // The height where the ray through the pixel meets the ground: marched down from the
    // highest ground the pack has, then bisected (the unbent ray; solveOnPlane bends it).
    double groundUnder(const Camera &c, glm::dvec2 px, glm::ivec2 vp) const {
        double lowM = 1e300, highM = -1e300; // every pack's terrain
        for (const auto &p : mMap->packs())
            if (const pack::TerrainInfo &t = p->manifest().terrain; t.maxM > t.minM)
                lowM = std::min(lowM, double(t.minM)), highM = std::max(highM, double(t.maxM));
        const bool terrain = highM > lowM;
        const double top = terrain ? highM + 1.0 : 0.0, bottom = terrain ? lowM - 1.0 : 0.0;
        if (!terrain)
            return mMap->groundHeight(glm::dvec2(rayOnPlane(c, px, vp, 0.0).value_or(c.targetEnu)));
        const auto a = rayOnPlane(c, px, vp, top), b = rayOnPlane(c, px, vp, bottom);
        if (!a || !b) return mMap->groundHeight(glm::dvec2(c.targetEnu));
        auto above = [&](double s) {
            const glm::dvec3 p = glm::mix(*a, *b, s);
            return p.z > mMap->groundHeight(glm::dvec2(p));
        };
        double lo = 0.0, hi = 1.0;
        constexpr int kSteps = 48;
        for (int i = 1; i <= kSteps; ++i)
            if (!above(double(i) / kSteps)) {
                lo = double(i - 1) / kSteps, hi = double(i) / kSteps;
                break;
            }
        for (int i = 0; i < 12; ++i)
            (above(0.5 * (lo + hi)) ? lo : hi) = 0.5 * (lo + hi);
        return glm::mix(*a, *b, hi).z;
    }

    // The drawn box of a building, block or landmark (scaled and moved when enhanced).
    std::optional<std::pair<glm::dvec3, glm::dvec3>> boxOf(std::uint32_t id,
                                                           std::uint32_t pack) const {
        if (pack > 0) { // another pack's: its record, carried into this frame
            const std::optional<FeatureInfo> f = mMap->featureInfo(id, pack);
            if (!f || !(f->heightM > 0.0) ||
                (f->kind != "building" && f->kind != "block" && f->kind != "landmark"))
                return std::nullopt;
            const auto &b = f->boundsM;
            return std::pair{glm::dvec3(b[0], b[1], f->baseM),
                             glm::dvec3(b[2], b[3], f->baseM + f->heightM)};
        }
        const pack::Feature *it = pack::findFeature(mMap->manifest(), id);
        if (id == 0 || !it || !(it->heightM > 0.0f)) return std::nullopt;
        using K = pack::FeatureKind;
        if (it->kind != K::Building && it->kind != K::Block && it->kind != K::Landmark)
            return std::nullopt;
        const auto &b = it->boundsM;
        glm::dvec3 lo(b[0], b[1], it->baseM), hi(b[2], b[3], it->baseM + it->heightM);
        for (const LandmarkState &l : mLandmarks->active())
            if (l.featureId == id) {
                const glm::dvec3 c(0.5 * (lo + hi).x + l.offsetM.x, 0.5 * (lo + hi).y + l.offsetM.y,
                                   lo.z);
                const glm::dvec3 half(0.5 * (hi - lo).x * l.scale, 0.5 * (hi - lo).y * l.scale,
                                      0.0);
                return std::pair{c - half,
                                 glm::dvec3(glm::dvec2(c + half), lo.z + (hi.z - lo.z) * l.scale)};
            }
        return std::pair{lo, hi};
    }

    MapRenderer *mMap;
    const LandmarkFrame *mLandmarks;
    std::function<std::array<double, 4>()> mDataBounds;
};

} // namespace

std::unique_ptr<ViewProbe> makeRendererProbe(MapRenderer &map, const LandmarkFrame &landmarks,
                                             std::function<std::array<double, 4>()> dataBounds) {
    return std::make_unique<RendererProbe>(map, landmarks, std::move(dataBounds));
}

} // namespace loamap
