// SPDX-License-Identifier: MIT
// A building: its footprint, mesh and name, held or away.
#include "model/building.h"

#include <utility>

namespace loamap::prep {

const Polygon Building::kNone;
const std::shared_ptr<const ModelMesh> Building::kNoMesh;
const std::string Building::kNoName;

void Building::setFootprint(Polygon footprint) {
    const auto d = bounds(footprint);
    mBoxM = {float(d[0]), float(d[1]), float(d[2]), float(d[3])};
    mVertices = std::uint32_t(footprint.outer.size());
    mDetail.make().footprint = std::move(footprint);
}

void Building::setMesh(std::shared_ptr<const ModelMesh> mesh) {
    mHasMesh = mesh != nullptr;
    mDetail.make().mesh = std::move(mesh);
}

void Building::setName(std::string name) {
    if (!name.empty() || mDetail.get()) mDetail.make().name = std::move(name);
}

void Building::goAway(bool keepName) {
    away = true;
    if (!keepName || name().empty()) {
        mDetail.reset();
        return;
    }
    mDetail.make().footprint = Polygon{}; // frees both rings
    mDetail.make().mesh.reset();
}

} // namespace loamap::prep
