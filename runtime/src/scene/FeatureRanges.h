// SPDX-License-Identifier: MIT
// Per-feature draws: a city tile's triangles come in runs of one feature (the
// decoders emit a feature's triangles together), so each pass can draw only the index ranges
// of the features it shows — the opaque pass those fully shown, the translucent pass those
// fading — instead of the whole tile with every other feature culled vertex by vertex. The
// vertex stage still decides each feature exactly; the ranges are a conservative pre-filter.
// Pure (no GL).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace loamap {

/** Indices [first, first + count) of an index buffer. */
struct IndexRange {
    std::uint32_t first = 0, count = 0;
};

/** Consecutive triangles of one feature. */
struct FeatureRun {
    std::uint32_t feature = 0;
    IndexRange range;
};

/** A tile whose features interleave so much that it would need more runs than this share of
 *  its triangles is drawn whole (ranges would cost more draw calls than they save). */
inline constexpr std::uint32_t kMinTrianglesPerRun = 4;

/** The runs of `indices` (whole triangles), the feature of a triangle being that of its first
 *  vertex, `featureOf(vertex)`; empty when the runs would be too short to pay. */
template <typename FeatureOf>
std::vector<FeatureRun> featureRuns(std::span<const std::uint32_t> indices, FeatureOf featureOf) {
    std::vector<FeatureRun> runs;
    const std::size_t triangles = indices.size() / 3;
    for (std::size_t t = 0; t < triangles; ++t) {
        const std::uint32_t f = featureOf(indices[3 * t]);
        if (runs.empty() || runs.back().feature != f)
            runs.push_back({f, {std::uint32_t(3 * t), 0}});
        runs.back().range.count += 3;
        if (runs.size() * kMinTrianglesPerRun > triangles + kMinTrianglesPerRun) return {};
    }
    return runs;
}

/** What a pass may show of a feature: alpha in [0, 1] from loa::featureAlpha() (times the
 *  colour's alpha in the shader). */
struct PassRanges {
    std::vector<IndexRange> opaque, translucent;
};

/** Splits `runs` into the ranges the opaque pass (alpha 1) and the translucent pass
 *  (0 < alpha < 1, or any alpha > 0 when `translucentColours`: a style colour is itself
 *  translucent) draw, merging neighbours. A feature within `kAlphaSlack` of a class boundary
 *  goes to both passes, so float differences from the shader never drop it (a feature fully
 *  shown has alpha exactly 1, the plateau of its contribution). */
inline constexpr float kAlphaSlack = 5e-4f;
template <typename AlphaOf>
void passRanges(std::span<const FeatureRun> runs, AlphaOf alphaOf, bool translucentColours,
                PassRanges &out) {
    out.opaque.clear();
    out.translucent.clear();
    auto add = [](std::vector<IndexRange> &v, const IndexRange &r) {
        if (!v.empty() && v.back().first + v.back().count == r.first)
            v.back().count += r.count;
        else
            v.push_back(r);
    };
    for (const FeatureRun &run : runs) {
        const float a = alphaOf(run.feature);
        if (a >= 0.999f - kAlphaSlack) add(out.opaque, run.range);
        if (a > 0.0f && (a < 0.999f + kAlphaSlack || translucentColours))
            add(out.translucent, run.range);
    }
}

} // namespace loamap
