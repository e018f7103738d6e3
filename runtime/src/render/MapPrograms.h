// SPDX-License-Identifier: MIT
// The programs the map draws with (city and terrain, colour, id and the sun's depth; sky, ground,
// route, the roads' minimum width), built
// from the embedded shaders and attached to the shared uniform blocks.
#pragma once

#include "gl/Objects.h"

#include <loamap/MapOptions.h>
#include <loamap/Result.h>

namespace loamap {

/** One fragment stage built with and without the depth cues (DEPTH_CUES) and the fog of the
 *  bent views (WITHOUT_FOG): a software rasterizer runs both sides of every branch, so a frame
 *  without them should carry no code for them. */
struct CueVariants {
    gl::Program plain{gl::NoCreate}, fog{gl::NoCreate}, cues{gl::NoCreate}, cuesFog{gl::NoCreate};
    const gl::Program &operator()(DepthCues c, bool fogged) const {
        return c == DepthCues::Off ? (fogged ? fog : plain) : (fogged ? cuesFog : cues);
    }
};

struct MapPrograms {
    /** The city's colour cut per pixel (lenses, landmark zones), and its ids. */
    gl::Program city{gl::NoCreate}, cityIds{gl::NoCreate};
    /** The city's colour where nothing cuts per pixel (no discard). */
    CueVariants cityPlain;
    gl::Program terrain{gl::NoCreate}, terrainIds{gl::NoCreate};
    gl::Program sky{gl::NoCreate}, route{gl::NoCreate};
    /** The ground beyond the extent, and over it. */
    gl::Program ground{gl::NoCreate};
    CueVariants groundInside;
    gl::Program roadLines{gl::NoCreate};
    gl::Program puck{gl::NoCreate};
    gl::Program featureState{gl::NoCreate}, label{gl::NoCreate}, marker{gl::NoCreate};
    /** The sun's depth map: city casters cut per pixel, or depth only; terrain. */
    gl::Program cityShadow{gl::NoCreate}, cityShadowPlain{gl::NoCreate},
        terrainShadow{gl::NoCreate};

    /** Compiles and links them all; a Shader error names the program and carries the log. */
    static Result<MapPrograms> build();
};

} // namespace loamap
