// SPDX-License-Identifier: MIT
// libFuzzer target for everything the runtime reads from the network: the pack container
// (header, manifest, sections) and tile blobs (glTF + Draco). The input is tried both as a
// whole pack and as a bare tile, so tile decoding is reached without the CRC gate.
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
            if (auto blob = reader->tileBlob(t)) (void)loamap::decodeTile(*blob);
    }
    (void)loamap::decodeTile({data, size});
    return 0;
}
