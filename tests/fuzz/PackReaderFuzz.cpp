// SPDX-License-Identifier: MIT
// libFuzzer target for everything the runtime reads from the network: the pack container
// (header, deflated manifest, sections, feature columns) and tile blobs (glTF + Draco or
// LOAMAP_prisms). The input is tried as a whole pack, as a bare tile and as a decompressed prism
// stream, so tile decoding is reached without the CRC and zlib gates.
#include "codec/TileCodec.h"

#include <loamap/pack/PackReader.h>

#include <cstddef>
#include <cstdint>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
    auto reader =
        loamap::pack::PackReader::fromBytes(std::vector<std::uint8_t>(data, data + size), "fuzz");
    if (reader) {
        for (std::size_t t = 0; t < reader->manifest().tiles.size(); ++t)
            if (auto blob = reader->tileBlob(t))
                (void)loamap::decodeTile(*blob, {.farVersions = true});
    }
    (void)loamap::decodeTile({data, size});
    // The compact geometry behind the inflate, with the far versions made from it.
    (void)loamap::decodePrismStream({data, size}, {.farVersions = true});

    return 0;
}
