// SPDX-License-Identifier: MIT
// The scene: the feature table and every feature's geometry for every LOA (buildings, blocks,
// landmarks, roads, areas), built from the generalization.
#pragma once

#include "features/mesh.h"
#include "generalize/generalize.h"

namespace loamap::prep {

class Split;

/** Frees the blocks' shapes (Cell::block and blockBoxM stay): `all` once they are meshed,
 *  else those another rank of `split` meshes (buildScene), before it does. */
void releaseBlockShapes(Generalization &g, const SourceData &data, const Split &split, bool all);

/** The feature table and every feature's geometry. */
Scene buildScene(const SourceData &data, const Generalization &g, const Settings &settings);
/** The same, each feature's geometry made on the rank that owns its shard (split/Split.h): on
 *  rank 0 the scene is the one process's (the other ranks' items as summaries), on another rank
 *  its part of it (features and items of the jobs it made; the landmarks, counts and ids as
 *  the one process's). */
Scene buildScene(const SourceData &data, const Generalization &g, const Settings &settings,
                 const Split &split);

} // namespace loamap::prep
