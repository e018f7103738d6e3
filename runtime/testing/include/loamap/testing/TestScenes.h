// SPDX-License-Identifier: MIT
#pragma once

#include <loamap/testing/Mesh.h>

#include <string_view>

namespace loamap::scenes {

/** The box scene: a 200 m square ground plane and a box of kBoxHalfM x 2 wide, kBoxHeightM tall. */
inline constexpr float kGroundHalfM = 100.0f;
inline constexpr float kBoxHalfM = 10.0f;
inline constexpr float kBoxHeightM = 30.0f;

/** A lit extruded box centred on the origin, standing on a ground plane at z = 0. */
MeshData boxOnGround();

/** Looks up a built-in scene by name ("box"); false when there is none. */
bool builtinScene(std::string_view name, MeshData &out);

} // namespace loamap::scenes
