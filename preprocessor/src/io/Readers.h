// SPDX-License-Identifier: MIT
// The reader registry: every input format the preprocessor reads, chosen by content (the
// first bytes), not by extension. A new format is one reader file plus one row in Readers.cpp.
#pragma once

#include "model/model.h"

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace loamap::prep {

struct SourceReader {
    std::string_view name;        ///< e.g. "osm"
    std::string_view description; ///< for messages and --help
    /** True when the file's first bytes (up to 4 KiB, fewer for short files) look like this
     *  format; `path` is for compressed containers that only the extension names. */
    bool (*sniff)(std::span<const std::uint8_t> head, std::string_view path);
    Result<SourceData> (*read)(const std::string &path, const Settings &settings);
};

/** Every registered reader, in the order they are tried. */
std::span<const SourceReader> sourceReaders();

/** Reads `path` with the first reader whose sniff accepts it; an error naming the file and the
 *  formats tried when none does. */
Result<SourceData> readSource(const std::string &path, const Settings &settings);

/** Adds the roads, open areas and places of the OSM file `path` to `data`, moved from the OSM
 *  reader's frame into `data`'s (through WGS84) and kept where they reach `data`'s bounds: the
 *  linework a 3D city model lacks (`--osm`). OSM buildings are not added. */
Result<void> addOsmLinework(SourceData &data, const std::string &path, const Settings &settings);

} // namespace loamap::prep
