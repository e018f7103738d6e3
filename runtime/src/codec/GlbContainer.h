// SPDX-License-Identifier: MIT
// The glTF 2.0 binary container of a tile, parsed without knowing the mesh codec: the JSON,
// the binary chunk and the one mesh primitive, read with nlohmann::json and checked field by
// field (a glTF loader's generality is not needed for a handful of fields, and the fuzzer
// found tinygltf's loader crashing on malformed JSON).
#pragma once

#include <loamap/Result.h>

#include <cstdint>
#include <nlohmann/json.hpp>
#include <span>

namespace loamap {

struct GlbPrimitive {
    nlohmann::json document;                   ///< the whole glTF JSON
    std::span<const std::uint8_t> binary;      ///< the BIN chunk (may be empty)
    const nlohmann::json *primitive = nullptr; ///< meshes[0].primitives[0], inside document
};

/** Parses the container; checks the header, chunk bounds, and that there is exactly one mesh
 *  with one primitive. */
Result<GlbPrimitive> parseGlb(std::span<const std::uint8_t> glb);

/** A non-negative integer member of a JSON object, or -1. */
long long intMember(const nlohmann::json &object, const char *key);

/** Bytes of bufferView `index` inside the binary chunk, bounds-checked. */
Result<std::span<const std::uint8_t>> bufferViewBytes(const GlbPrimitive &glb, long long index);

} // namespace loamap
