// SPDX-License-Identifier: MIT
// Label candidates: street names along their streets (ways of one name chained
// end to end), landmark names, place names and water names, each shaped with its glyphs.
#pragma once

#include "Shaper.h"
#include "model/model.h"

#include <loamap/pack/Manifest.h>

namespace loamap::prep {

struct TerrainGrid;

struct LabelSet {
    std::vector<pack::Label> labels;
    std::vector<pack::Poi> pois; ///< over their Poi labels
    pack::GlyphAtlas atlas;
    ShapeStats stats;
};

/** Streets: the roads of `network` (built first, on rank 0), by their `name`, else their
 *  `ref`; roads of one text that share an end node are chained, and stored as those roads.
 * Landmarks carry their feature id; water names sit at the largest polygon of each name. POIs get
 * their name and their category's icon (text/Icons.h); a charset label holds the characters the
 * runtime lays out itself (markers, attribution); with Settings::labels off it is the only label.
 * Heights from `terrain` when given. The glyphs are rasterized shared out over `split`
 * (Shaper::atlas). Errors: a font (label or icon) that cannot be opened. */
Result<LabelSet> buildLabels(const SourceData &data, const std::vector<pack::Landmark> &landmarks,
                             const pack::RoadNetwork &network, const Settings &settings,
                             const TerrainGrid *terrain, const Split &split);

} // namespace loamap::prep
