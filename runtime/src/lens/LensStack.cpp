// SPDX-License-Identifier: MIT
#include "LensStack.h"

#include "gl/Interface.h"

#include <algorithm>

namespace loamap {

namespace {

static_assert(kMaxLenses == LOAMAP_MAX_LENSES && kLensFieldTexels == LOAMAP_LENS_FIELD_TEXELS);

// The field depends on these only; the rest of a lens is uniforms.
bool sameShape(const GeneralizationLens &a, const GeneralizationLens &b) {
    return a.shape == b.shape && a.centreM == b.centreM && a.radiusM == b.radiusM &&
           a.pointsM == b.pointsM && a.softM == b.softM;
}

} // namespace

LensStack::LensStack(std::size_t loaCount, double marginM)
    : mLoaCount(loaCount), mMarginM(std::max(marginM, 0.0)) {}

Result<void> LensStack::place(Entry &e, const GeneralizationLens &lens, const Entry *old) {
    if (const std::string why = lensProblem(lens, mLoaCount); !why.empty())
        return fail(ErrorCode::InvalidArgument, why);
    const bool field = lens.shape != LensShape::Circle;
    e.lens = lens;
    e.slot = old ? old->slot : -1;
    if (!field) {
        e.slot = -1, e.field = {}, e.dirty = false;
        return {};
    }
    if (old && old->slot >= 0 && sameShape(old->lens, lens)) {
        e.field = old->field, e.dirty = old->dirty;
        e.windowed = old->windowed, e.windowCentreM = old->windowCentreM;
        return {};
    }
    if (e.slot < 0) {
        std::array<bool, kMaxLenses> used{};
        for (const auto &[id, other] : mLenses)
            if (other.slot >= 0 && &other != old) used[std::size_t(other.slot)] = true;
        e.slot = int(std::find(used.begin(), used.end(), false) - used.begin());
    }
    e.field = lensField(lens, mMarginM + lens.softM);
    e.dirty = true;
    // A long polyline: the whole-bounds field stays until followView draws a window.
    const auto &r = e.field.rectM;
    e.windowed =
        lens.shape == LensShape::Polyline && std::max(r[2] - r[0], r[3] - r[1]) / kLensFieldTexels >
                                                 lens.radiusM / kWindowTexelsPerRadius;
    e.windowCentreM.reset();
    return {};
}

void LensStack::followView(glm::dvec2 lookAtM) {
    for (auto &[id, e] : mLenses) {
        if (!e.windowed) continue;
        const glm::dvec2 at = lookAtM - translation(e.lens, lookAtM); // in the shape's frame
        const double side = kLensFieldTexels * e.lens.radiusM / kWindowTexelsPerRadius;
        if (e.windowCentreM && glm::distance(*e.windowCentreM, at) < 0.25 * side) continue;
        const double m = mMarginM + e.lens.softM + 1.0;
        const auto b = shapeBounds(e.lens);
        const std::array<double, 4> rect = {
            std::max(at.x - 0.5 * side, b[0] - m), std::max(at.y - 0.5 * side, b[1] - m),
            std::min(at.x + 0.5 * side, b[2] + m), std::min(at.y + 0.5 * side, b[3] + m)};
        if (rect[2] <= rect[0] || rect[3] <= rect[1]) continue; // the view is away from it
        e.field = polylineFieldIn(e.lens, rect, mMarginM + e.lens.softM);
        e.windowCentreM = at;
        e.dirty = true;
    }
}

Result<LensId> LensStack::add(const GeneralizationLens &lens) {
    if (mLenses.size() >= kMaxLenses)
        return fail(ErrorCode::InvalidArgument,
                    "at most " + std::to_string(kMaxLenses) + " lenses at once");
    Entry e;
    if (auto ok = place(e, lens, nullptr); !ok) return tl::unexpected(ok.error());
    const LensId id = mNext++;
    e.stamp = ++mStamp;
    mLenses.emplace(id, std::move(e));
    return id;
}

Result<void> LensStack::update(LensId id, const GeneralizationLens &lens) {
    auto it = mLenses.find(id);
    if (it == mLenses.end())
        return fail(ErrorCode::InvalidArgument, "no lens " + std::to_string(id));
    Entry e;
    if (auto ok = place(e, lens, &it->second); !ok) return ok;
    e.stamp = ++mStamp;
    it->second = std::move(e);
    return {};
}

void LensStack::mirror(const LensStack &source, const std::function<glm::dvec2(glm::dvec2)> &at) {
    for (auto it = mLenses.begin(); it != mLenses.end();)
        it = source.mLenses.count(it->first) ? std::next(it) : mLenses.erase(it);
    if (mLoaCount == 0) return;
    const glm::dvec2 o = at(glm::dvec2(0.0));
    const auto along = [&](glm::dvec2 v) { return at(v) - o; }; // a vector: turned, not moved
    for (const auto &[id, s] : source.mLenses) {
        const auto mine = mLenses.find(id);
        if (mine != mLenses.end() && mine->second.stamp == s.stamp) continue;
        GeneralizationLens l = s.lens;
        // World shapes are places; shapes anchored at the look-at or the user are offsets.
        const bool world = l.anchor == LensAnchor::World;
        const auto carry = [&](glm::dvec2 p) { return world ? at(p) : along(p); };
        l.centreM = carry(l.centreM);
        for (glm::dvec2 &p : l.pointsM)
            p = carry(p);
        l.offsetM = along(l.offsetM);
        l.loa = std::min<std::uint32_t>(l.loa, std::uint32_t(mLoaCount - 1));
        Entry e;
        if (!place(e, l, mine != mLenses.end() ? &mine->second : nullptr)) continue;
        e.stamp = s.stamp;
        mLenses.insert_or_assign(id, std::move(e));
    }
}

bool LensStack::remove(LensId id) { return mLenses.erase(id) > 0; }

const GeneralizationLens *LensStack::find(LensId id) const {
    auto it = mLenses.find(id);
    return it == mLenses.end() ? nullptr : &it->second.lens;
}

glm::dvec2 LensStack::translation(const GeneralizationLens &l, glm::dvec2 lookAtM) const {
    if (l.anchor == LensAnchor::Location) {
        if (!mLocationM) return l.offsetM + lookAtM;
        if (!std::isfinite(mHeadingDeg)) return l.offsetM + *mLocationM;
        const double h = glm::radians(mHeadingDeg);
        const glm::dvec2 ahead(std::sin(h), std::cos(h)), right(std::cos(h), -std::sin(h));
        return *mLocationM + right * l.offsetM.x + ahead * l.offsetM.y;
    }
    return l.offsetM + (l.anchor == LensAnchor::LookAt ? lookAtM : glm::dvec2(0.0));
}

double LensStack::Placed::distance(glm::dvec2 p) const {
    if (circle) return glm::distance(p, placeM) - radiusM;
    return fieldDistance(*field, p - placeM);
}

std::vector<LensStack::Placed> LensStack::placed(glm::dvec2 lookAtM) const {
    std::vector<std::pair<const GeneralizationLens *, const Entry *>> order;
    for (const auto &[id, e] : mLenses)
        order.emplace_back(&e.lens, &e);
    std::stable_sort(order.begin(), order.end(), [](const auto &a, const auto &b) {
        return a.first->priority > b.first->priority;
    });
    std::vector<Placed> out;
    for (const auto &[l, e] : order) {
        Placed p;
        p.circle = l->shape == LensShape::Circle;
        p.loa = l->loa;
        p.softM = l->softM;
        p.radiusM = l->radiusM;
        const glm::dvec2 t = translation(*l, lookAtM);
        p.placeM = p.circle ? t + l->centreM : t; // a circle is analytic about its centre
        p.field = p.circle ? nullptr : &e->field;
        p.slot = std::max(e->slot, 0);
        out.push_back(p);
    }
    return out;
}

gl::LensBlock LensStack::block(glm::dvec2 lookAtM, bool perFragment) const {
    const std::vector<Placed> order = placed(lookAtM);
    gl::LensBlock b{};
    for (std::size_t i = 0; i < order.size() && i < kMaxLenses; ++i) {
        const Placed &l = order[i];
        b.shape[i][0] = l.circle ? 0.0f : 1.0f;
        b.shape[i][1] = float(l.loa);
        b.shape[i][2] = float(l.softM);
        b.shape[i][3] = float(l.radiusM);
        b.place[i][0] = float(l.placeM.x), b.place[i][1] = float(l.placeM.y);
        b.place[i][2] = float(l.slot);
        for (int k = 0; k < 4; ++k)
            b.rect[i][k] = l.circle ? 0.0f : float(l.field->rectM[std::size_t(k)]);
    }
    b.count[0] = int(std::min(order.size(), kMaxLenses));
    b.count[1] = perFragment ? 1 : 0;
    return b;
}

const gl::Texture &LensStack::fields() {
    if (!mTexture) { // first use, or the context was lost: every field again
        const std::vector<float> far(std::size_t(kLensFieldTexels) * kLensFieldTexels * kMaxLenses,
                                     1e4f);
        mTexture = gl::Texture();
        gl::Texture::setTightUnpacking();
        mTexture.image2D(GL_R16F, kLensFieldTexels, kLensFieldTexels * GLsizei(kMaxLenses), GL_RED,
                         GL_FLOAT, far.data());
        mTexture.setFilter(GL_LINEAR, GL_LINEAR); // R16F is filterable in ES 3.0
        mTexture.setWrap(GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
        for (auto &[id, e] : mLenses)
            e.dirty = e.slot >= 0;
    }
    for (auto &[id, e] : mLenses) {
        if (!e.dirty || e.slot < 0) continue;
        gl::Texture::setTightUnpacking();
        mTexture.subImageRows(e.slot * kLensFieldTexels, kLensFieldTexels, kLensFieldTexels, GL_RED,
                              GL_FLOAT, e.field.distancesM.data());
        e.dirty = false;
        ++mUploads;
    }
    return mTexture;
}

std::vector<LensStack::Region> LensStack::regions(glm::dvec2 lookAtM) const {
    std::vector<Region> out;
    for (const auto &[id, e] : mLenses) {
        const auto b = shapeBounds(e.lens);
        const glm::dvec2 t = translation(e.lens, lookAtM);
        const double grow = e.lens.softM + 2.0 * mMarginM;
        out.push_back({{b[0] + t.x - grow, b[1] + t.y - grow, b[2] + t.x + grow, b[3] + t.y + grow},
                       e.lens.loa});
    }
    return out;
}

} // namespace loamap
