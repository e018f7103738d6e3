// SPDX-License-Identifier: MIT
#include "LensWeights.h"

#include <algorithm>
#include <cmath>

namespace loamap {

namespace {

bool blockLike(pack::FeatureKind k) {
    return k == pack::FeatureKind::Building || k == pack::FeatureKind::Block;
}

} // namespace

LensWeights::LensWeights(std::vector<LensStack::Placed> lenses, const FeatureTable &features)
    : mLenses(std::move(lenses)), mFeatures(features) {
    if (mLenses.size() > kMaxLenses) mLenses.resize(kMaxLenses);
}

std::uint32_t LensWeights::ancestor(std::uint32_t id, std::uint32_t level) const {
    std::uint32_t cur = id;
    for (std::size_t k = 0; k < pack::kMaxLoas; ++k) {
        const std::uint32_t p = mFeatures.parent(cur);
        if (mFeatures.span(cur).loa >= level || p == FeatureTable::kNoParent ||
            mFeatures.kind(p) == 0xFF || mFeatures.span(p).loa <= mFeatures.span(cur).loa)
            break;
        cur = p;
    }
    return cur;
}

glm::vec4 LensWeights::box(std::uint32_t id) const {
    const auto &b = mFeatures.bounds(id);
    return {0.5f * (b[0] + b[2]), 0.5f * (b[1] + b[3]), 0.5f * (b[2] - b[0]), 0.5f * (b[3] - b[1])};
}

float LensWeights::weightFromGap(std::size_t i, double s, double scale, bool &ambiguous) const {
    // The shader reads half floats through the texture filter: trust the sign of s only
    // beyond a metre and a fraction of the distances involved.
    const double slack = 1.0 + 0.004 * std::abs(scale);
    const double soft = mLenses[i].softM;
    ambiguous = ambiguous || std::abs(s) < slack || (soft > 0.0 && std::abs(s - soft) < slack);
    if (soft <= 0.0) return s <= 0.0 ? 1.0f : 0.0f;
    return float(std::clamp(1.0 - s / soft, 0.0, 1.0));
}

float LensWeights::boxWeight(std::size_t i, const glm::vec4 &box, bool &ambiguous) const {
    // The shader's shortcut: far from the lens the centre alone decides (weight 0).
    const double d0 = mLenses[i].distance(glm::dvec2(box.x, box.y));
    const double reach = glm::length(glm::dvec2(box.z, box.w));
    if (d0 - reach > mLenses[i].softM) {
        const double slack = 1.0 + 0.004 * std::abs(d0);
        ambiguous = ambiguous || d0 - reach - mLenses[i].softM < slack;
        return 0.0f;
    }
    const glm::dvec2 q = glm::dvec2(box.z, box.w) / 3.0;
    double d = 1e300;
    for (int y = -1; y <= 1; ++y)
        for (int x = -1; x <= 1; ++x)
            d = std::min(
                d, mLenses[i].distance(glm::dvec2(box.x, box.y) + 2.0 * q * glm::dvec2(x, y)));
    return weightFromGap(i, d - glm::length(q), d, ambiguous);
}

float LensWeights::pointWeight(std::size_t i, glm::vec2 p, bool &ambiguous) const {
    const double d = mLenses[i].distance(glm::dvec2(p));
    return weightFromGap(i, d, d, ambiguous);
}

float LensWeights::alpha(std::uint32_t id, float alphaDist, std::uint32_t dom, bool &ambiguous) {
    const FeatureSpan &f = mFeatures.span(id);
    const bool block = blockLike(f.kind);
    float taken = 0.0f, shown = 0.0f;
    for (std::size_t i = 0; i < mLenses.size(); ++i) {
        const std::uint32_t l = mLenses[i].loa;
        float w = 0.0f;
        if (block) {
            // Cached by the ancestor deciding: every building of a block shares it.
            const std::uint32_t a = ancestor(id, std::max(dom, l));
            const std::uint64_t key = (std::uint64_t(i) << 32) | a;
            auto it = mBoxCache.find(key);
            if (it == mBoxCache.end()) {
                bool amb = false;
                const float bw = boxWeight(i, box(a), amb);
                it = mBoxCache.emplace(key, Cached{bw, amb}).first;
            }
            w = it->second.weight;
            ambiguous = ambiguous || it->second.ambiguous;
        } else if (f.kind == pack::FeatureKind::Landmark) {
            w = boxWeight(i, box(id), ambiguous);
        } else {
            w = pointWeight(i, mFeatures.centre(id), ambiguous);
        }
        w *= 1.0f - taken;
        const bool member = block ? l == f.loa : (l >= f.loa && l <= f.lastLoa);
        if (member) shown += w;
        taken += w;
    }
    return alphaDist * (1.0f - taken) + shown;
}

} // namespace loamap
