// SPDX-License-Identifier: MIT
// The shared uniform blocks' contents from the camera, options and bend. Pure (no GL calls).
#pragma once

#include "gl/UniformBlocks.h"

#include <loamap/Camera.h>
#include <loamap/MapOptions.h>
#include <loamap/pack/Manifest.h>

namespace loamap {

/** Camera, light and, while `bend` is on, the distance fog of the bent views. */
gl::FrameBlock frameBlock(const Camera &camera, double aspect, const MapStyle &style,
                          const Bend &bend);
/** `snap`: 0 cross-fade .. 1 only the dominant LOA (options.snap, or the snap at rest);
 *  `referenceEnu`: where LOA distances are measured from (the eye or the focus). */
gl::LoaBlock loaBlock(const pack::Manifest &manifest, const LoaOptions &options, float snap,
                      const glm::dvec3 &referenceEnu);
gl::BendBlock bendBlock(const Bend &bend);

} // namespace loamap
