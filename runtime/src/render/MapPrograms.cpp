// SPDX-License-Identifier: MIT
#include "MapPrograms.h"

#include "gl/Draw.h"
#include "gl/Interface.h"

#include <loamap/shaders/feature_state.h>
#include <loamap/shaders/ground.h>
#include <loamap/shaders/ground_inside.h>
#include <loamap/shaders/label.h>
#include <loamap/shaders/map.h>
#include <loamap/shaders/map_ids.h>
#include <loamap/shaders/map_plain.h>
#include <loamap/shaders/map_shadow.h>
#include <loamap/shaders/map_shadow_plain.h>
#include <loamap/shaders/marker.h>
#include <loamap/shaders/puck.h>
#include <loamap/shaders/road_lines.h>
#include <loamap/shaders/route.h>
#include <loamap/shaders/sky.h>
#include <loamap/shaders/terrain.h>
#include <loamap/shaders/terrain_ids.h>
#include <loamap/shaders/terrain_shadow.h>

namespace loamap {

namespace {

Result<void> link(gl::Program &into, std::string_view name, std::string_view vertex,
                  std::string_view fragment) {
    Result<gl::Program> built = gl::Program::build(name, vertex, fragment);
    if (!built) return tl::unexpected(built.error());
    if (auto ok = gl::UniformBlocks::attach(*built); !ok) return tl::unexpected(ok.error());
    into.swap(*built);
    return {};
}

// `source` with `defines` after its #version line.
std::string withDefines(std::string_view source, std::string_view defines) {
    const std::size_t line = source.find('\n') + 1;
    return std::string(source.substr(0, line)) + std::string(defines) +
           std::string(source.substr(line));
}

} // namespace

unsigned leftOut(const MapOptions &o, bool bent, bool lensed) {
    return (bent ? 0u : kWithoutBend) |
           (lensed && o.loa.lensCut == LensCut::Fragment ? 0u : kWithoutLenses) |
           (o.style.depthCues == DepthCues::Off ? kWithoutDepthCues : 0u) |
           (o.style.depthCues == DepthCues::Shadows ? 0u : kWithoutShadows) |
           (o.loa.transition == TransitionMode::Vertical ? 0u : kWithoutGrowth) |
           (o.style.colourByHeight ? 0u : kWithoutHeightColours);
}

const gl::Program &ProgramVariants::get(unsigned bits, const gl::Program &general) const {
    auto [at, added] = mBuilt.try_emplace(bits);
    if (added) {
        std::string defines(mDefines);
        if (bits & kWithoutBend) defines += "#define WITHOUT_BEND 1\n#define WITHOUT_FOG 1\n";
        if (bits & kWithoutDepthCues) defines += "#define WITHOUT_DEPTH_CUES 1\n";
        if (bits & kWithoutGrowth) defines += "#define WITHOUT_GROWTH 1\n";
        if (bits & kWithoutHeightColours) defines += "#define WITHOUT_HEIGHT_COLOURS 1\n";
        if (bits & kWithoutLenses) defines += "#define WITHOUT_LENSES 1\n";
        if (bits & kWithoutShadows) defines += "#define WITHOUT_SHADOWS 1\n";
        if (bits & kWithoutLensState) defines += "#define WITHOUT_LENS_STATE 1\n";
        gl::Program p{gl::NoCreate};
        if (link(p, mName, withDefines(mVertex, defines), withDefines(mFragment, defines))) {
            p.use();
            p.set("u_shadowMap", LOAMAP_TEX_SHADOW); // (inactive without the cues)
            at->second.emplace(std::move(p));
        }
    }
    return at->second ? *at->second : general;
}

MapPrograms::MapPrograms()
    : mCityPlain(shaders::map_plain::kName, shaders::map_plain::kVertex,
                 shaders::map_plain::kFragment, "#define WITHOUT_BLOCK_FLOOR 1\n"),
      mCityFloor(shaders::map_plain::kName, shaders::map_plain::kVertex,
                 shaders::map_plain::kFragment),
      mCityCut(shaders::map::kName, shaders::map::kVertex, shaders::map::kFragment),
      mGroundInside(shaders::ground_inside::kName, shaders::ground_inside::kVertex,
                    shaders::ground_inside::kFragment),
      mGroundBeyond(shaders::ground::kName, shaders::ground::kVertex, shaders::ground::kFragment),
      mFeatureState(shaders::feature_state::kName, shaders::feature_state::kVertex,
                    shaders::feature_state::kFragment) {}

Result<MapPrograms> MapPrograms::build() {
    MapPrograms out;
    const struct {
        std::string_view name, vertex, fragment;
        gl::Program *program;
    } table[] = {
        {shaders::map::kName, shaders::map::kVertex, shaders::map::kFragment, &out.city},
        {shaders::map_ids::kName, shaders::map_ids::kVertex, shaders::map_ids::kFragment,
         &out.cityIds},
        {shaders::terrain::kName, shaders::terrain::kVertex, shaders::terrain::kFragment,
         &out.terrain},
        {shaders::terrain_ids::kName, shaders::terrain_ids::kVertex,
         shaders::terrain_ids::kFragment, &out.terrainIds},
        {shaders::sky::kName, shaders::sky::kVertex, shaders::sky::kFragment, &out.sky},
        {shaders::ground::kName, shaders::ground::kVertex, shaders::ground::kFragment, &out.ground},
        {shaders::route::kName, shaders::route::kVertex, shaders::route::kFragment, &out.route},
        {shaders::road_lines::kName, shaders::road_lines::kVertex, shaders::road_lines::kFragment,
         &out.roadLines},
        {shaders::puck::kName, shaders::puck::kVertex, shaders::puck::kFragment, &out.puck},
        {shaders::feature_state::kName, shaders::feature_state::kVertex,
         shaders::feature_state::kFragment, &out.featureState},
        {shaders::label::kName, shaders::label::kVertex, shaders::label::kFragment, &out.label},
        {shaders::marker::kName, shaders::marker::kVertex, shaders::marker::kFragment, &out.marker},
        {shaders::map_shadow::kName, shaders::map_shadow::kVertex, shaders::map_shadow::kFragment,
         &out.cityShadow},
        {shaders::map_shadow_plain::kName, shaders::map_shadow_plain::kVertex,
         shaders::map_shadow_plain::kFragment, &out.cityShadowPlain},
        {shaders::terrain_shadow::kName, shaders::terrain_shadow::kVertex,
         shaders::terrain_shadow::kFragment, &out.terrainShadow},
    };
    for (const auto &row : table)
        if (auto ok = link(*row.program, row.name, row.vertex, row.fragment); !ok)
            return tl::unexpected(ok.error());
    // The receivers of the sun's shadows read its depth map on a unit of their own.
    for (const gl::Program *p : {&out.city, &out.terrain, &out.ground}) {
        p->use();
        p->set("u_shadowMap", LOAMAP_TEX_SHADOW);
    }
    return out;
}

} // namespace loamap
