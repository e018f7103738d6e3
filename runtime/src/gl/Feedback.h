// SPDX-License-Identifier: MIT
// Transform feedback capture: runs a vertex program over points with rasterization off and
// returns what it wrote, so tests compare GLSL functions with their C++ twins.
#pragma once

#include "Objects.h"

#include <vector>

namespace loamap::gl {

/** Runs `program` (built with its feedback varyings, interleaved) over `count` points of `vao`;
 *  returns `floatsPerPoint` floats per point. */
std::vector<float> captureFeedback(const Program &program, const VertexArray &vao, int count,
                                   int floatsPerPoint);

} // namespace loamap::gl
