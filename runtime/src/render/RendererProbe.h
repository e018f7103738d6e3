// SPDX-License-Identifier: MIT
// The scene as the camera controller sees it through a MapRenderer: points are drawn
// through the view mode's bend, and the surface under a pixel is the picked feature's box or
// the ground the road network's node heights give.
#pragma once

#include "landmarks/LandmarkFrame.h"

#include <loamap/CameraController.h>
#include <loamap/MapRenderer.h>

#include <array>
#include <functional>
#include <memory>

namespace loamap {

/** A probe over `map` and its landmark frame (`landmarks`: the enhanced landmarks move and
 *  scale the boxes under a pixel); both are kept by reference and must outlive the probe.
 *  `dataBounds`: the box the views' bend spans (every pack's, with several). */
std::unique_ptr<ViewProbe> makeRendererProbe(MapRenderer &map, const LandmarkFrame &landmarks,
                                             std::function<std::array<double, 4>()> dataBounds);

} // namespace loamap
