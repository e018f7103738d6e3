// SPDX-License-Identifier: MIT
// The shared uniform blocks' contents from the camera, options and bend. Pure (no GL calls).
#pragma once

#include "gl/UniformBlocks.h"

#include <loamap/Camera.h>
#include <loamap/MapOptions.h>
#include <loamap/pack/Manifest.h>

namespace loamap {

gl::FrameBlock frameBlock(const Camera &camera, double aspect, const MapStyle &style);
gl::LoaBlock loaBlock(const pack::Manifest &manifest, const LoaOptions &options);
gl::BendBlock bendBlock(const Bend &bend);

} // namespace loamap
