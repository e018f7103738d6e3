// SPDX-License-Identifier: MIT
#include <loamap/Landmarks.h>

#include <algorithm>
#include <cmath>

namespace loamap {

float landmarkBlend(float a, float b, float t) {
    t = std::clamp(t, 0.0f, 1.0f);
    const float t2 = t * t, t3 = t2 * t;
    const float v = a * (1.0f - 3.0f * t2 + 2.0f * t3) + b * (3.0f * t2 - 2.0f * t3);
    return std::clamp(v, std::min(a, b), std::max(a, b));
}

float landmarkScale(float d, float dStart, float dEnd, float eps, float breathing) {
    if (!(dStart > 0.0f) || !(dEnd > dStart)) return 1.0f;
    eps = std::clamp(eps, 0.0f, 0.5f * (dEnd - dStart));
    auto inner = [&](float x) {
        const float ratio = x / dStart;
        return breathing > 0.0f ? std::pow(ratio, 1.0f - breathing) : ratio;
    };
    // Below d_start the formula's target d/d_start is < 1, so blend(1, d/d_start, t) dips a
    // little under 1 before rising: a landmark would shrink below its real size just before
    // its interval. We keep the thesis' blend but never go below 1 (still continuous, and
    // monotone from d_start - eps on).
    if (eps > 0.0f && d >= dStart - eps && d < dStart + eps)
        return std::max(1.0f, landmarkBlend(1.0f, inner(d), (d - (dStart - eps)) / (2.0f * eps)));
    if (d >= dStart + eps && d < dEnd - eps) return inner(d);
    if (eps > 0.0f && d >= dEnd - eps && d < dEnd + eps)
        return landmarkBlend(inner(d), 1.0f, (d - (dEnd - eps)) / (2.0f * eps));
    if (eps == 0.0f && d >= dStart && d < dEnd) return inner(d);
    return 1.0f;
}

int resolveDisplacement(std::vector<LandmarkState> &lms, const DisplacementSettings &s) {
    const std::vector<glm::vec2> start = [&] {
        std::vector<glm::vec2> o;
        for (const auto &l : lms)
            o.push_back(l.offsetM);
        return o;
    }();
    int it = 0;
    for (; it < s.maxIterations; ++it) {
        bool any = false;
        for (std::size_t i = 0; i < lms.size(); ++i) {
            for (std::size_t j = i + 1; j < lms.size(); ++j) {
                LandmarkState &a = lms[i];
                LandmarkState &b = lms[j];
                const glm::vec2 pa = a.centreEnu + a.offsetM, pb = b.centreEnu + b.offsetM;
                const float need = s.zeta * (a.scale * a.radiusM + b.scale * b.radiusM);
                glm::vec2 d = pb - pa;
                float dist = glm::length(d);
                if (dist >= need) continue;
                any = true;
                // The thesis pseudocode adds o_j where it should subtract it and pushes along
                // an unnormalised vector; we push each centre away from the other along the
                // unit direction between the displaced centres, which is what it intends.
                const glm::vec2 n = dist > 1e-4f ? d / dist : glm::vec2(1.0f, 0.0f);
                const float push = s.fraction * (need - dist);
                const float sum = a.scale + b.scale;
                a.offsetM -= n * (push * b.scale / sum); // the larger-scaled one moves less
                b.offsetM += n * (push * a.scale / sum);
            }
        }
        if (!any) break;
    }
    if (s.maxStepM > 0.0f) {
        for (std::size_t i = 0; i < lms.size(); ++i) {
            const glm::vec2 delta = lms[i].offsetM - start[i];
            const float len = glm::length(delta);
            if (len > s.maxStepM) lms[i].offsetM = start[i] + delta * (s.maxStepM / len);
        }
    }
    return it;
}

Squeeze landmarkSqueeze(glm::vec2 v, float r, float s, float zeta) {
    Squeeze q;
    const float zone = zeta * s * r;
    const float rho = glm::length(v);
    if (s <= 1.0001f || r <= 0.0f || rho >= zone) return q;
    q.inside = true;
    const glm::vec2 n = rho > 1e-4f ? v / rho : glm::vec2(1.0f, 0.0f);
    // [r, zeta s r] maps linearly onto [s r, zeta s r]; the thesis' s / (zeta s - 1) slope is this
    // map for zeta = 2. Centres inside the footprint go to its scaled edge.
    const float rho2 = rho <= r ? s * r : s * r + (rho - r) * s * (zeta - 1.0f) / (zeta * s - 1.0f);
    q.translationM = n * (rho2 - rho);
    // Inverse-linear shrink towards the landmark, never below 1 / (zeta s).
    q.scale = std::clamp(rho / zone, 1.0f / (zeta * s), 1.0f);
    return q;
}

} // namespace loamap
