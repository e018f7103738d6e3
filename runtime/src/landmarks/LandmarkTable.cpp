// SPDX-License-Identifier: MIT
#include "LandmarkTable.h"

#include <algorithm>
#include <cmath>

namespace loamap {

LandmarkTable taskLandmarks(const std::vector<pack::Landmark> &pack, std::span<const float> ground,
                            const LandmarkOptions &o, std::span<const glm::dvec2> turns) {
    std::vector<pack::Landmark> all = pack;
    std::vector<bool> enabled(all.size(), true);
    for (const LandmarkOverride &v : o.overrides) {
        if (v.landmark >= all.size()) continue; // validated by setOptions
        pack::Landmark &l = all[v.landmark];
        enabled[v.landmark] = v.enabled;
        if (v.weight) l.weight = *v.weight;
        if (v.dStartM) l.dStartM = *v.dStartM;
        if (v.dEndM) l.dEndM = *v.dEndM;
    }
    if (o.routeTurnBoostM > 0.0f && !turns.empty()) {
        float top = 0.0f;
        for (const pack::Landmark &l : all)
            top = std::max(top, std::abs(l.weight));
        for (pack::Landmark &l : all) {
            const glm::dvec2 c(l.centroidM[0], l.centroidM[1]);
            const bool near = std::any_of(turns.begin(), turns.end(), [&](glm::dvec2 t) {
                return glm::distance(c, t) <= double(o.routeTurnBoostM) + l.radiusM;
            });
            if (near) l.weight += 2.0f * top + 1.0f; // above every unboosted one, order kept
        }
    }
    LandmarkTable t;
    for (std::size_t i = 0; i < all.size(); ++i)
        if (enabled[i]) {
            t.landmarks.push_back(all[i]);
            t.groundM.push_back(i < ground.size() ? ground[i] : 0.0f);
        }
    return t;
}

} // namespace loamap
