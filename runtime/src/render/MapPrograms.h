// SPDX-License-Identifier: MIT
// The programs the map draws with (city and terrain, colour, id and the sun's depth; sky, ground,
// route, the roads' minimum width), built
// from the embedded shaders and attached to the shared uniform blocks.
#pragma once

#include "gl/Objects.h"

#include <loamap/MapOptions.h>
#include <loamap/Result.h>

namespace loamap {

struct MapPrograms {
    /** The city's colour: cut per pixel (lenses, landmark zones), or plain (no discard)
     *  without or with the depth cues. */
    gl::Program city{gl::NoCreate}, cityPlain{gl::NoCreate}, cityPlainCues{gl::NoCreate},
        cityIds{gl::NoCreate};
    gl::Program terrain{gl::NoCreate}, terrainIds{gl::NoCreate};
    gl::Program sky{gl::NoCreate}, route{gl::NoCreate};
    /** The ground beyond the extent, and over it without or with the depth cues. */
    gl::Program ground{gl::NoCreate}, groundInside{gl::NoCreate}, groundInsideCues{gl::NoCreate};
    gl::Program roadLines{gl::NoCreate};
    gl::Program puck{gl::NoCreate};
    gl::Program featureState{gl::NoCreate}, label{gl::NoCreate}, marker{gl::NoCreate};
    /** The sun's depth map: city casters cut per pixel, or depth only; terrain. */
    gl::Program cityShadow{gl::NoCreate}, cityShadowPlain{gl::NoCreate},
        terrainShadow{gl::NoCreate};

    /** The plain city program for `cues`. */
    const gl::Program &cityPlainFor(DepthCues cues) const {
        return cues == DepthCues::Off ? cityPlain : cityPlainCues;
    }

    /** The program of the ground over the extent for `cues`. */
    const gl::Program &groundInsideFor(DepthCues cues) const {
        return cues == DepthCues::Off ? groundInside : groundInsideCues;
    }

    /** Compiles and links them all; a Shader error names the program and carries the log. */
    static Result<MapPrograms> build();
};

} // namespace loamap
