// SPDX-License-Identifier: MIT
// Stepped terrain: the draped kinds of the city tiles in view, from straight above, into the
// drape texture (same LOA weights, no bend, no fog), for the terrain shader to paint; and the
// key that tells a cached pass it holds this frame's draws already.
#include "render/MapRendererImpl.h"

namespace loamap {

MapRenderer::Impl::PassKey
MapRenderer::Impl::passKey(const Frame &f, const std::array<double, 4> &region, int size) const {
    PassKey key{region,
                camera.eyeEnu,
                camera.targetEnu,
                reference(),
                shownLocation.valid ? shownLocation.positionM : glm::dvec2(0.0),
                f.snap,
                inputsVersion,
                size,
                {},
                {}};
    for (const CityDraw &c : f.city)
        key.tiles.push_back(c.tile);
    // Landmarks at the resolution settled() compares them with (1e-4 of scale, 1 mm).
    for (const LandmarkState &l : landmarks.active())
        key.landmarks.insert(key.landmarks.end(),
                             {float(l.featureId), std::round(l.scale * 1e4f),
                              std::round(l.offsetM.x * 1e3f), std::round(l.offsetM.y * 1e3f)});
    return key;
}

void MapRenderer::Impl::renderDrape(Frame &f, int width, int height) {
    const pack::Manifest &m = pack->manifest();
    const auto &tb = m.terrain.boundsM;
    std::array<double, 4> region{tb[0], tb[1], tb[2], tb[3]};
    if (!f.city.empty()) {
        std::array<double, 4> u{1e300, 1e300, -1e300, -1e300};
        for (const CityDraw &c : f.city) {
            const auto &t = m.tiles[c.tile];
            u = {std::min(u[0], double(t.boundsM[0])), std::min(u[1], double(t.boundsM[1])),
                 std::max(u[2], double(t.boundsM[3])), std::max(u[3], double(t.boundsM[4]))};
        }
        region = {std::max(region[0], u[0]), std::max(region[1], u[1]), std::min(region[2], u[2]),
                  std::min(region[3], u[3])};
    }
    // Fitted to the ground in view (unbent views: a bend shows more than the plain frustum):
    // the screen's edges cast onto the lowest and highest terrain, 5 % around.
    if (!f.bend.active()) {
        std::array<double, 4> seen{1e300, 1e300, -1e300, -1e300};
        bool all = true;
        for (int k = 0; k < 16 && all; ++k) {
            const double t = (k % 4) / 3.0;
            const glm::dvec2 px = k < 4    ? glm::dvec2(t * width, 0.0)
                                  : k < 8  ? glm::dvec2(t * width, double(height))
                                  : k < 12 ? glm::dvec2(0.0, t * height)
                                           : glm::dvec2(double(width), t * height);
            for (const double z : {double(m.terrain.minM), double(m.terrain.maxM)}) {
                const auto hit = rayOnPlane(camera, px, {width, height}, z);
                if (!hit) {
                    all = false; // above the horizon: the whole region may show
                    break;
                }
                seen = {std::min(seen[0], hit->x), std::min(seen[1], hit->y),
                        std::max(seen[2], hit->x), std::max(seen[3], hit->y)};
            }
        }
        if (all) {
            const double mx = 0.05 * (seen[2] - seen[0]), my = 0.05 * (seen[3] - seen[1]);
            region = {std::max(region[0], seen[0] - mx), std::max(region[1], seen[1] - my),
                      std::min(region[2], seen[2] + mx), std::min(region[3], seen[3] + my)};
        }
    }
    if (!(region[2] > region[0] && region[3] > region[1])) return;
    const int size = DrapeTexture::sizeFor(width, height);
    PassKey key = passKey(f, region, size);
    if (drapeKey && *drapeKey == key) return; // the texture holds this frame's drape
    drapeKey = std::move(key);
    ++drapeRenders;
    gl::FrameBlock fb = frameBlock(camera, 1.0, options.style, Bend{});
    const glm::mat4 vp(drapeViewProjection(region, m.terrain.minM - 50.0, m.terrain.maxM + 100.0));
    std::copy_n(&vp[0][0], 16, fb.viewProj);
    blocks.setFrame(fb);
    blocks.setBend(bendBlock(Bend{}));
    blocks.bind();
    FrameStats ignored;
    drape.render(region, size, [&] {
        const unsigned without = leftOut(options, false, lenses->size() > 0);
        drawCity({programs.cityPlain(without), programs.cityCut(without),
                  without & kWithoutLenses ? &programs.cityFloor(without) : nullptr},
                 f.city, m, options.loa, cityInputs(drapedKinds()),
                 {features.get(), reference(), f.snap, f.lenses,
                  f.lensWeights ? &*f.lensWeights : nullptr, f.bend},
                 ignored);
    });
    blocks.setBend(bendBlock(f.bend)); // the caller restores the frame block
}

} // namespace loamap
