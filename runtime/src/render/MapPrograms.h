// SPDX-License-Identifier: MIT
// The programs the map draws with (city and terrain, colour, id and the sun's depth; sky, ground,
// route, the roads' minimum width), built
// from the embedded shaders and attached to the shared uniform blocks.
#pragma once

#include "gl/Objects.h"

#include <loamap/MapOptions.h>
#include <loamap/Result.h>

#include <map>
#include <optional>
#include <string_view>

namespace loamap {

/** What a frame leaves out of a program built in variants: a software rasterizer runs both
 *  sides of every branch, so a frame without a bend, depth cues, the vertical transition's growth
 *  or colours by height should carry no code for them. */
enum ProgramWithout : unsigned {
    kWithoutBend = 1u,          ///< no bend, so no fog either (WITHOUT_BEND, WITHOUT_FOG)
    kWithoutDepthCues = 2u,     ///< WITHOUT_DEPTH_CUES
    kWithoutGrowth = 4u,        ///< the alpha transition (WITHOUT_GROWTH)
    kWithoutHeightColours = 8u, ///< WITHOUT_HEIGHT_COLOURS
    kWithoutLenses = 16u,       ///< no lens cuts per fragment (WITHOUT_LENSES)
    kWithoutShadows = 32u,      ///< no sun shadows (contact cues, or none: WITHOUT_SHADOWS)
    kWithoutLensState = 64u, ///< no lens at all: the feature state skips them (WITHOUT_LENS_STATE)
};

/** What a frame with `options` leaves out, `bent` or not, with lenses or none. */
unsigned leftOut(const MapOptions &options, bool bent, bool lensed);

/** A program whose variants are built on first use, each with the defines of its bits (and the
 *  set's own) after the #version line of both stages. */
class ProgramVariants {
  public:
    ProgramVariants(std::string_view name, std::string_view vertex, std::string_view fragment,
                    std::string_view defines = {})
        : mName(name), mVertex(vertex), mFragment(fragment), mDefines(defines) {}
    /** The variant without `bits`; `general` (which has everything) if it fails to build. */
    const gl::Program &get(unsigned bits, const gl::Program &general) const;

  private:
    std::string_view mName, mVertex, mFragment, mDefines;
    mutable std::map<unsigned, std::optional<gl::Program>> mBuilt; // nullopt: failed to build
};

struct MapPrograms {
    /** The city's colour cut per pixel (lenses, landmark zones) with everything, and its ids. */
    gl::Program city{gl::NoCreate}, cityIds{gl::NoCreate};
    /** The blocks' floors (where a landmark's zone clips a block) without a discard, without
     *  `bits` (kWithoutLenses: no lens cuts them per fragment). */
    const gl::Program &cityFloor(unsigned bits) const {
        return mCityFloor.get(bits & ~kWithoutLenses, city);
    }
    /** The city's colour cut per pixel without `bits`. */
    const gl::Program &cityCut(unsigned bits) const { return mCityCut.get(bits, city); }
    /** The city's colour where nothing cuts per pixel (no discard), without `bits`. */
    const gl::Program &cityPlain(unsigned bits) const {
        return mCityPlain.get(bits & ~kWithoutLenses, city);
    }
    gl::Program terrain{gl::NoCreate}, terrainIds{gl::NoCreate};
    gl::Program sky{gl::NoCreate}, route{gl::NoCreate};
    /** The ground beyond the extent, and over it, without `bits` (the ground has no growth
     *  and no colours by height). */
    gl::Program ground{gl::NoCreate};
    const gl::Program &groundInside(unsigned bits) const {
        return mGroundInside.get(bits & (kWithoutBend | kWithoutDepthCues | kWithoutShadows),
                                 ground);
    }
    const gl::Program &groundBeyond(unsigned bits) const {
        return mGroundBeyond.get(bits & (kWithoutBend | kWithoutDepthCues | kWithoutShadows),
                                 ground);
    }
    gl::Program roadLines{gl::NoCreate};
    gl::Program puck{gl::NoCreate};
    gl::Program featureState{gl::NoCreate}, label{gl::NoCreate}, marker{gl::NoCreate};
    /** The per-feature LOA state without the bend's code in a frame without a bend, and
     *  without the lenses' in a frame without lenses: unrolled, their loops would run every
     *  iteration on a software rasterizer. */
    const gl::Program &featureStateFor(bool bent, bool lensed) const {
        return mFeatureState.get((bent ? 0u : kWithoutBend) | (lensed ? 0u : kWithoutLensState),
                                 featureState);
    }
    /** The sun's depth map: city casters cut per pixel, or depth only; terrain. */
    gl::Program cityShadow{gl::NoCreate}, cityShadowPlain{gl::NoCreate},
        terrainShadow{gl::NoCreate};

    /** Compiles and links them all; a Shader error names the program and carries the log. */
    static Result<MapPrograms> build();
    MapPrograms();

  private:
    ProgramVariants mCityPlain, mCityFloor, mCityCut, mGroundInside, mGroundBeyond, mFeatureState;
};

} // namespace loamap
