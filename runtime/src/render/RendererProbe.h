// SPDX-License-Identifier: MIT
// The scene as the camera controller sees it through a MapRenderer (issue 15): points are drawn
// through the view mode's bend, and the surface under a pixel is the picked feature's box or
// the ground the road network's node heights give.
#pragma once

#include <loamap/CameraController.h>
#include <loamap/MapRenderer.h>

#include <memory>

namespace loamap {

/** A probe over `map` (kept by reference; it must outlive the probe). */
std::unique_ptr<ViewProbe> makeRendererProbe(MapRenderer &map);

} // namespace loamap
