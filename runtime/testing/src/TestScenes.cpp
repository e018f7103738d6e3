// SPDX-License-Identifier: MIT
#include <loamap/testing/TestScenes.h>

namespace loamap::scenes {

MeshData boxOnGround() {
    MeshData m = makeGroundQuad(glm::vec2(-kGroundHalfM), glm::vec2(kGroundHalfM), 0.0f,
                                glm::u8vec4(170, 190, 150, 255));
    m.append(makeBox(glm::vec3(-kBoxHalfM, -kBoxHalfM, 0.0f),
                     glm::vec3(kBoxHalfM, kBoxHalfM, kBoxHeightM), glm::u8vec4(200, 120, 90, 255)));
    return m;
}

bool builtinScene(std::string_view name, MeshData &out) {
    if (name == "box") {
        out = boxOnGround();
        return true;
    }
    return false;
}

} // namespace loamap::scenes
