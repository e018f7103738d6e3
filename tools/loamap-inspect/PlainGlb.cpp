// SPDX-License-Identifier: MIT
#include "PlainGlb.h"

#include <loamap/pack/Glb.h>

#include <algorithm>
#include <array>
#include <nlohmann/json.hpp>

namespace loamap::tools {

namespace {

template <typename T> void append(std::vector<std::uint8_t> &out, const std::vector<T> &v) {
    const auto *p = reinterpret_cast<const std::uint8_t *>(v.data());
    out.insert(out.end(), p, p + v.size() * sizeof(T));
}

} // namespace

std::vector<std::uint8_t> plainGlb(const TileMesh &m) {
    using nlohmann::json;
    std::vector<float> ids(m.featureIds.begin(), m.featureIds.end());
    std::vector<std::uint8_t> bin;
    json views = json::array();
    auto view = [&](auto &data, int target) {
        const std::size_t at = bin.size();
        append(bin, data);
        views.push_back({{"buffer", 0},
                         {"byteOffset", at},
                         {"byteLength", bin.size() - at},
                         {"target", target}});
        return int(views.size() - 1);
    };
    std::array<float, 3> lo{1e30f, 1e30f, 1e30f}, hi{-1e30f, -1e30f, -1e30f};
    for (const glm::vec3 &p : m.positions)
        for (int a = 0; a < 3; ++a)
            lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
    const int vp = view(m.positions, 34962), vn = view(m.normals, 34962), vf = view(ids, 34962);
    const int vi = view(m.indices, 34963);
    const std::size_t n = m.positions.size();
    json doc = {
        {"asset", {{"version", "2.0"}, {"generator", "loamap-inspect --extract"}}},
        {"scene", 0},
        {"scenes", {{{"nodes", {0}}}}},
        // ENU is z-up; glTF is y-up: (x, y, z) -> (x, z, -y), column-major.
        {"nodes", {{{"mesh", 0}, {"matrix", {1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1}}}}},
        {"meshes",
         {{{"primitives",
            {{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}, {"_FEATURE_ID_0", 2}}},
              {"indices", 3},
              {"mode", 4}}}}}}},
        {"accessors",
         {{{"bufferView", vp},
           {"componentType", 5126},
           {"count", n},
           {"type", "VEC3"},
           {"min", lo},
           {"max", hi}},
          {{"bufferView", vn}, {"componentType", 5126}, {"count", n}, {"type", "VEC3"}},
          {{"bufferView", vf}, {"componentType", 5126}, {"count", n}, {"type", "SCALAR"}},
          {{"bufferView", vi},
           {"componentType", 5125},
           {"count", m.indices.size()},
           {"type", "SCALAR"}}}},
        {"bufferViews", views},
        {"buffers", {{{"byteLength", bin.size()}}}}};
    return pack::writeGlb(doc.dump(), bin);
}

} // namespace loamap::tools
