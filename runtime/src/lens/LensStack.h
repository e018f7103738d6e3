// SPDX-License-Identifier: MIT
// The renderer's generalization lenses: ids, priority order, the field texture
// (one slot of kLensFieldTexels rows per polygon or polyline lens, re-rasterized only when its
// shape changes: moving a lens or changing its LOA, priority or anchor is a uniform update),
// the LensBlock of each frame, and the regions whose tiles the lenses need.
#pragma once

#include "gl/Objects.h"
#include "gl/UniformBlocks.h"
#include "lens/LensField.h"

#include <loamap/Lenses.h>
#include <loamap/Result.h>

#include <array>
#include <functional>
#include <map>
#include <optional>
#include <vector>

namespace loamap {

/** Where a generalization lens shows `loa` (xy bounds x0, y0, x1, y1, world frame). */
struct LensRegion {
    std::array<double, 4> boundsM;
    std::uint32_t loa;
};

class LensStack {
  public:
    /** Needs a current GL context (allocates the field texture). `marginM`: how far beyond a
     *  shape a decision may reach (the largest footprint radius of the pack's blocks). */
    LensStack(std::size_t loaCount, double marginM);

    /** InvalidArgument (with the reason) for a lens that cannot be drawn or a full stack. */
    Result<LensId> add(const GeneralizationLens &lens);
    Result<void> update(LensId id, const GeneralizationLens &lens);
    /** False when there is no such lens. */
    bool remove(LensId id);
    std::size_t size() const noexcept { return mLenses.size(); }
    const GeneralizationLens *find(LensId id) const;

    /** A lens as the shaders see it this frame. */
    struct Placed {
        bool circle = true;
        std::uint32_t loa = 0;
        double softM = 0.0, radiusM = 0.0;
        glm::dvec2 placeM{0.0};           ///< circle centre, or the field's translation
        const LensField *field = nullptr; ///< polygons and polylines
        int slot = 0;
        /** Signed distance from `p` (world): the twin of lensDistance() in lens.glsl. */
        double distance(glm::dvec2 p) const;
    };
    /** The lenses by priority (highest first, then by id), those anchored at the look-at
     *  moved there: the order of the block and of the CPU twin. */
    std::vector<Placed> placed(glm::dvec2 lookAtM) const;
    /** The frame's block (the same order). */
    gl::LensBlock block(glm::dvec2 lookAtM, bool perFragment) const;
    /** The field texture, with every changed field uploaded (render thread). */
    const gl::Texture &fields();
    /** Forgets the texture (inside a gl::ContextLostScope); fields() makes it again. */
    void forgetGl() { mTexture = gl::Texture(gl::NoCreate); }
    /** Fields uploaded so far (a moved lens uploads none). */
    std::size_t uploads() const noexcept { return mUploads; }

    /** Where each lens may change what is drawn (world frame: shape bounds grown by its soft
     *  edge and twice the margin: a building follows its block's disc), with its LOA. */
    using Region = LensRegion;
    std::vector<Region> regions(glm::dvec2 lookAtM) const;

    /** Polyline lenses too long for one field over their bounds to resolve their half-width
     *  (a route of many kilometres) get a field over a window about the look-at instead, of
     *  kWindowTexelsPerRadius texels per half-width, redrawn when the look-at has moved a
     *  quarter of the window away: call it every frame (a moved window uploads its field). */
    void followView(glm::dvec2 lookAtM);
    static constexpr double kWindowTexelsPerRadius = 4.0;

    /** Makes this stack hold `source`'s lenses under the same ids, their shapes carried into
     *  this stack's frame by `at` (a point of the source's local metres to this one's): another
     *  pack shown in the same frame shows the same lenses. Only lenses changed since the last
     *  call are carried (a moved lens is cheap here too); an LOA this pack lacks becomes its
     *  last. */
    void mirror(const LensStack &source, const std::function<glm::dvec2(glm::dvec2)> &at);

    /** Where LensAnchor::Location lenses are this frame: the shown position and its heading
     *  (degrees clockwise from north; NaN: unknown, the offset is not turned); none: at the
     *  look-at. */
    void setLocation(std::optional<glm::dvec2> positionM, double headingDeg) {
        mLocationM = positionM, mHeadingDeg = headingDeg;
    }

  private:
    struct Entry {
        GeneralizationLens lens;
        LensField field; // polygons and polylines
        int slot = -1;
        bool dirty = false;
        bool windowed = false;                   ///< followView draws its field
        std::optional<glm::dvec2> windowCentreM; ///< shape frame
        std::uint64_t stamp = 0;                 ///< changed by add/update (mirror: the source's)
    };
    Result<void> place(Entry &entry, const GeneralizationLens &lens, const Entry *old);
    glm::dvec2 translation(const GeneralizationLens &lens, glm::dvec2 lookAtM) const;

    std::optional<glm::dvec2> mLocationM;
    double mHeadingDeg = 0.0;
    std::size_t mLoaCount;
    double mMarginM;
    std::map<LensId, Entry> mLenses;
    LensId mNext = 1;
    std::uint64_t mStamp = 0;
    gl::Texture mTexture{gl::NoCreate}; // made by fields()
    std::size_t mUploads = 0;
};

} // namespace loamap
