// SPDX-License-Identifier: MIT
#include <loamap/MapRenderer.h>

#include "gl/GlCheck.h"
#include "gl/Interface.h"
#include "gl/Objects.h"
#include "landmarks/LandmarkBlock.h"
#include "scene/TileCache.h"

#include <loamap/Isocontours.h>
#include <loamap/shaders/map.h>
#include <loamap/shaders/map_ids.h>
#include <loamap/shaders/terrain.h>
#include <loamap/shaders/terrain_ids.h>

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <tuple>
#include <unordered_map>
#include <thread>

namespace loamap {

namespace {

constexpr int kFeatureTexWidth = 2048; // two texels per feature: 1024 features per row
constexpr int kMaxLoas = 16;           // LOAMAP_MAX_LOAS in loa_transition.glsl

struct Plane {
    glm::dvec3 n;
    double d;
};

// Frustum planes from a view-projection matrix (Gribb/Hartmann), pointing inwards.
std::array<Plane, 6> frustumPlanes(const glm::dmat4& m) {
    std::array<Plane, 6> p;
    const glm::dvec4 r0(m[0][0], m[1][0], m[2][0], m[3][0]), r1(m[0][1], m[1][1], m[2][1], m[3][1]),
        r2(m[0][2], m[1][2], m[2][2], m[3][2]), r3(m[0][3], m[1][3], m[2][3], m[3][3]);
    const glm::dvec4 rows[6] = {r3 + r0, r3 - r0, r3 + r1, r3 - r1, r3 + r2, r3 - r2};
    for (int i = 0; i < 6; ++i) {
        const double len = glm::length(glm::dvec3(rows[i]));
        p[i] = {glm::dvec3(rows[i]) / len, rows[i].w / len};
    }
    return p;
}

bool boxInFrustum(const std::array<Plane, 6>& planes, const std::array<float, 6>& b) {
    for (const Plane& pl : planes) {
        const glm::dvec3 positive(pl.n.x >= 0 ? b[3] : b[0], pl.n.y >= 0 ? b[4] : b[1], pl.n.z >= 0 ? b[5] : b[2]);
        if (glm::dot(pl.n, positive) + pl.d < 0) return false;
    }
    return true;
}

glm::u8vec4 rgb(int r, int g, int b) { return {r, g, b, 255}; }

} // namespace

float MapRenderer::contribution(const std::array<float, 4>& r, float d) {
    if (d < r[0] || d > r[3]) return 0.0f;
    if (d < r[1]) return (d - r[0]) / std::max(r[1] - r[0], 1e-3f);
    if (d <= r[2]) return 1.0f;
    return (r[3] - d) / std::max(r[3] - r[2], 1e-3f);
}

struct MapRenderer::Impl {
    std::shared_ptr<const pack::PackReader> pack;
    MapOptions options;
    Camera camera;
    gl::Program program{gl::NoCreate};
    gl::Program idProgram{gl::NoCreate};
    gl::Texture features{gl::NoCreate};
    std::unique_ptr<TileCache> cache;
    std::uint64_t frame = 0;
    // Landmark enhancement state.
    gl::Buffer landmarkUbo{gl::NoCreate};
    LandmarkBlock uploaded{};
    bool uploadedValid = false;
    std::vector<LandmarkState> active;
    std::unordered_map<std::uint32_t, glm::vec2> lastOffsets;
    // Per-feature deformation (translation x, y, scale, clip flag), one texel per id.
    gl::Texture deformTex{gl::NoCreate};
    std::vector<float> deform;
    std::vector<std::uint32_t> touched; // ids not at identity
    int deformRows = 1;
    // Feature centres (bounds centres, as in the feature texture) and a grid over them.
    std::vector<glm::vec2> centre;
    std::vector<std::uint8_t> kind;
    std::vector<std::array<float, 4>> bounds;
    std::unordered_map<std::uint32_t, const pack::Landmark*> landmarkById;
    float gridX0 = 0, gridY0 = 0, gridCell = 50.0f;
    int gridW = 1, gridH = 1;
    std::vector<std::vector<std::uint32_t>> grid;
    // Terrain.
    gl::Program terrainProgram{gl::NoCreate};
    gl::Program terrainIdProgram{gl::NoCreate};
    std::map<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>, std::uint32_t> terrainTile; // (level, x, y) -> tile
    std::vector<std::uint32_t> terrainRoots;
    std::uint32_t terrainMaxLevel = 0;
    struct SteppedGpu {
        gl::Buffer vertices{GL_ARRAY_BUFFER};
        gl::Buffer indices{GL_ELEMENT_ARRAY_BUFFER};
        gl::VertexArray vao;
        GLsizei indexCount = 0;
        double base = 0.0, step = 0.0;
        const GpuTile* source = nullptr;
    };
    std::unordered_map<std::uint32_t, std::unique_ptr<SteppedGpu>> stepped;
    gl::Texture lensTex{gl::NoCreate};
    std::array<double, 3> lensKey{-1e300, 0, 0};

    Isovalues isovalues() const {
        const auto& t = pack->manifest().terrain;
        Isovalues iso = options.terrainStepM ? Isovalues{t.minM, *options.terrainStepM}
                                             : isovaluesForLevels(t.minM, t.maxM, options.terrainLevels);
        if (options.isoBaseM) iso.baseM = *options.isoBaseM;
        return iso;
    }

    void indexTerrain() {
        const auto& tiles = pack->manifest().tiles;
        for (std::uint32_t i = 0; i < tiles.size(); ++i) {
            if (tiles[i].loa != pack::kTerrainLoa) continue;
            terrainTile[{tiles[i].level, tiles[i].x, tiles[i].y}] = i;
            terrainMaxLevel = std::max(terrainMaxLevel, tiles[i].level);
            if (tiles[i].level == 0) terrainRoots.push_back(i);
        }
    }

    // Quadtree LOD: refine while a cell of the tile covers more than terrainPixelError
    // pixels, and only once every child is resident (else draw the parent and ask for them).
    void selectTerrain(std::uint32_t idx, const std::array<Plane, 6>& planes, const Bend& bd, int height,
                       std::vector<const GpuTile*>& out, std::vector<std::uint32_t>& outIdx, FrameStats& st) {
        const pack::TileEntry& t = pack->manifest().tiles[idx];
        if (!bentBoxInFrustum(planes, t.boundsM, bd)) return;
        const glm::dvec3 e = camera.eyeEnu;
        const glm::dvec3 q(std::clamp(e.x, double(t.boundsM[0]), double(t.boundsM[3])),
                           std::clamp(e.y, double(t.boundsM[1]), double(t.boundsM[4])),
                           std::clamp(e.z, double(t.boundsM[2]), double(t.boundsM[5])));
        const double dist = std::max(1.0, glm::distance(e, q));
        const double cell = double(t.boundsM[3] - t.boundsM[0]) / 64.0;
        const double px = cell * height / (2.0 * dist * std::tan(glm::radians(camera.fovYDeg) * 0.5));
        if (px > options.terrainPixelError && t.level < terrainMaxLevel) {
            std::vector<std::uint32_t> kids;
            for (std::uint32_t k = 0; k < 4; ++k) {
                auto it = terrainTile.find({t.level + 1, t.x * 2 + (k & 1), t.y * 2 + (k >> 1)});
                if (it != terrainTile.end()) kids.push_back(it->second);
            }
            bool ready = !kids.empty();
            for (std::uint32_t c : kids) ready = cache->request(c, frame) != nullptr && ready;
            if (ready) {
                for (std::uint32_t c : kids) selectTerrain(c, planes, bd, height, out, outIdx, st);
                return;
            }
        }
        ++st.tilesNeeded;
        if (cache->hasFailed(idx)) return;
        if (const GpuTile* g = cache->request(idx, frame)) {
            out.push_back(g);
            outIdx.push_back(idx);
        }
    }

    const SteppedGpu* steppedFor(std::uint32_t idx, const GpuTile* g, FrameStats& st) {
        const Isovalues iso = isovalues();
        auto& slot = stepped[idx];
        if (slot && slot->source == g && slot->base == iso.baseM && slot->step == iso.stepM) return slot.get();
        const auto t0 = std::chrono::steady_clock::now();
        const SteppedMesh m = tessellateSteps(g->cpuPositions, g->cpuIndices, iso, 2, g->cpuNormals);
        st.tessellationMs += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        struct V {
            float pos[3];
            float quantized;
            float normal[3];
            float stepNormal[3];
            std::uint32_t feature;
        };
        static_assert(sizeof(V) == 44);
        const std::uint32_t feature = g->cpuFeatureIds.empty() ? 0 : g->cpuFeatureIds.front();
        std::vector<V> vs(m.vertices.size());
        for (std::size_t i = 0; i < vs.size(); ++i) {
            const StepVertex& s = m.vertices[i];
            vs[i] = {{s.positionEnu.x, s.positionEnu.y, s.positionEnu.z}, s.quantizedM,
                     {s.smoothNormal.x, s.smoothNormal.y, s.smoothNormal.z}, {s.normal.x, s.normal.y, s.normal.z}, feature};
        }
        auto out = std::make_unique<SteppedGpu>();
        out->vao.bind();
        out->vertices.setData(vs.data(), vs.size() * sizeof(V));
        out->vao.attribute(out->vertices, gl::kAttrPosition, 3, GL_FLOAT, false, sizeof(V), offsetof(V, pos));
        out->vao.attribute(out->vertices, gl::kAttrQuantized, 1, GL_FLOAT, false, sizeof(V), offsetof(V, quantized));
        out->vao.attribute(out->vertices, gl::kAttrNormal, 3, GL_FLOAT, false, sizeof(V), offsetof(V, normal));
        out->vao.attribute(out->vertices, gl::kAttrStepNormal, 3, GL_FLOAT, false, sizeof(V), offsetof(V, stepNormal));
        out->vao.attributeInt(out->vertices, gl::kAttrFeature, 1, GL_UNSIGNED_INT, sizeof(V), offsetof(V, feature));
        out->indices.setData(m.indices.data(), m.indices.size() * sizeof(std::uint32_t));
        glBindVertexArray(0);
        out->indexCount = GLsizei(m.indices.size());
        out->base = iso.baseM;
        out->step = iso.stepM;
        out->source = g;
        slot = std::move(out);
        return slot.get();
    }

    void updateLens() {
        const std::array<double, 3> key{options.lensCentreEnu.x * 1e-3 + options.lensCentreEnu.y, options.lensRadiusM, options.lensSoftnessM};
        if (key == lensKey && lensTex) return;
        lensKey = key;
        const auto& b = pack->manifest().terrain.boundsM;
        constexpr int N = 256;
        std::vector<std::uint8_t> px(N * N);
        for (int j = 0; j < N; ++j)
            for (int i = 0; i < N; ++i) {
                const double x = b[0] + (b[2] - b[0]) * (i + 0.5) / N, y = b[1] + (b[3] - b[1]) * (j + 0.5) / N;
                const double d = glm::distance(glm::dvec2(x, y), options.lensCentreEnu);
                const double v = std::clamp((options.lensRadiusM + 0.5 * options.lensSoftnessM - d) /
                                                std::max(options.lensSoftnessM, 1e-3), 0.0, 1.0);
                px[std::size_t(j) * N + i] = std::uint8_t(std::lround(v * 255.0));
            }
        lensTex = gl::Texture();
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        lensTex.image2D(GL_R8, N, N, GL_RED, GL_UNSIGNED_BYTE, px.data());
        lensTex.setFilter(GL_LINEAR, GL_LINEAR);
        lensTex.setWrap(GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
    }

    void drawTerrain(const gl::Program& p, const std::vector<const GpuTile*>& tiles, const std::vector<std::uint32_t>& idx,
                     int width, int height, FrameStats& st) {
        if (tiles.empty()) return;
        const auto& terr = pack->manifest().terrain;
        const bool isStepped = options.terrain == TerrainMode::Stepped;
        p.use();
        const glm::dmat4 vp = camera.viewProjection(double(width) / height);
        glUniformMatrix4fv(p.uniform("u_viewProj"), 1, GL_FALSE, glm::value_ptr(glm::mat4(vp)));
        glUniform3fv(p.uniform("u_eyeEnu"), 1, glm::value_ptr(glm::vec3(camera.eyeEnu)));
        glUniform1i(p.uniform("u_stepped"), isStepped ? 1 : 0);
        glUniform1i(p.uniform("u_gammaMode"), int(options.gammaMode));
        glUniform1f(p.uniform("u_gamma"), float(options.gamma));
        glUniform2f(p.uniform("u_gammaRangeM"), float(options.gammaNearM), float(options.gammaFarM));
        updateLens();
        glUniform1i(p.uniform("u_lens"), 2);
        lensTex.bind(2);
        glUniform4f(p.uniform("u_lensBoundsM"), terr.boundsM[0], terr.boundsM[1], terr.boundsM[2], terr.boundsM[3]);
        glUniform1i(p.uniform("u_terrainStyle"), int(options.terrainStyle));
        std::array<float, 18> ramp{};
        for (int i = 0; i < 6; ++i)
            for (int c = 0; c < 3; ++c) ramp[std::size_t(i * 3 + c)] = options.terrainRamp[std::size_t(i)][c];
        glUniform3fv(p.uniform("u_ramp"), 6, ramp.data());
        glUniform2f(p.uniform("u_heightRangeM"), terr.minM, terr.maxM);
        const Isovalues iso = isovalues();
        glUniform2f(p.uniform("u_isoBaseStepM"), float(iso.baseM), float(iso.stepM));
        glUniform1i(p.uniform("u_indexEvery"), options.indexEvery);
        glUniform3fv(p.uniform("u_lightDirEnu"), 1, glm::value_ptr(glm::normalize(options.towardsLightEnu)));
        glUniform1f(p.uniform("u_ambient"), options.ambient);
        const Bend bd = bend();
        glUniform1i(p.uniform("u_bendEnabled"), bd.active() ? 1 : 0);
        glUniform3f(p.uniform("u_bendOrigin"), float(bd.originEnu.x), float(bd.originEnu.y), float(bd.originEnu.z));
        glUniform3f(p.uniform("u_bendForward"), float(bd.forwardEnu.x), float(bd.forwardEnu.y), float(bd.forwardEnu.z));
        glUniform4f(p.uniform("u_bendParams"), float(bd.s0M), float(bd.radiusM), float(bd.angleRad), float(bd.sigma));
        glDisable(GL_CULL_FACE); // skirts and walls are seen from both sides at grazing angles
        for (std::size_t i = 0; i < tiles.size(); ++i) {
            GLsizei count = tiles[i]->indexCount;
            if (isStepped) {
                const SteppedGpu* s = steppedFor(idx[i], tiles[i], st);
                s->vao.bind();
                count = s->indexCount;
            } else {
                tiles[i]->vao.bind();
                glVertexAttrib1f(gl::kAttrQuantized, 0.0f);
                glVertexAttrib3f(gl::kAttrStepNormal, 0.0f, 0.0f, 1.0f);
            }
            glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, nullptr);
            st.drawCalls++;
            st.terrainTiles++;
            st.terrainTriangles += std::uint64_t(count / 3);
            st.triangles += std::uint64_t(count / 3);
        }
        glBindVertexArray(0);
        glEnable(GL_CULL_FACE);
    }

    struct TerrainSelection {
        std::vector<const GpuTile*> tiles;
        std::vector<std::uint32_t> idx;
    };
    TerrainSelection terrainSel;

    // View mode animation: from `bendFrom` (captured when the mode changed) to the target.
    Bend bendFrom;
    std::chrono::steady_clock::time_point viewSwitch{};
    bool animating = false;

    Bend targetBend() const {
        Bend b = bendFor(camera, options.view);
        if (options.view != ViewMode::Perspective) {
            if (options.focusDistanceM) b.s0M = *options.focusDistanceM;
            if (options.bendRadiusM) b.radiusM = *options.bendRadiusM;
            if (options.bendAngleDeg) b.angleRad = glm::radians(*options.bendAngleDeg);
        }
        return b;
    }

    Bend bend() const {
        const Bend target = targetBend();
        if (!animating || options.viewTransitionSeconds <= 0.0) return target;
        const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - viewSwitch).count() /
                         options.viewTransitionSeconds;
        if (t >= 1.0) return target;
        const double smooth = t * t * (3.0 - 2.0 * t);
        return mixBends(bendFrom, target, smooth);
    }
    // Id pass target.
    gl::Framebuffer idFbo{gl::NoCreate};
    gl::Renderbuffer idColor{gl::NoCreate};
    gl::Renderbuffer idDepth{gl::NoCreate};
    int idWidth = 0, idHeight = 0;

    std::array<float, 4> range(std::uint32_t loa) const {
        if (!options.loaRangeOverrides.empty()) return options.loaRangeOverrides[loa];
        return pack->manifest().loas[loa].rangeM;
    }

    void uploadFeatures() {
        const auto& fs = pack->manifest().features;
        const std::uint32_t maxId = fs.empty() ? 0 : fs.back().id;
        const int texels = int(maxId + 1) * 2;
        const int rows = std::max(1, (texels + kFeatureTexWidth - 1) / kFeatureTexWidth);
        std::vector<float> data(std::size_t(rows) * kFeatureTexWidth * 4, 0.0f);
        auto heightOf = [&](std::uint32_t id) -> float {
            auto it = std::lower_bound(fs.begin(), fs.end(), id, [](const pack::Feature& f, std::uint32_t v) { return f.id < v; });
            return (it != fs.end() && it->id == id) ? it->heightM : 0.0f;
        };
        for (const pack::Feature& f : fs) {
            float* a = &data[std::size_t(f.id) * 8];
            a[0] = 0.5f * (f.boundsM[0] + f.boundsM[2]);
            a[1] = 0.5f * (f.boundsM[1] + f.boundsM[3]);
            a[2] = f.heightM;
            a[3] = f.generalizesTo ? heightOf(f.generalizesTo) : 0.0f;
            a[4] = float(int(f.kind) + 16 * f.loa + 256 * f.lastLoa); // kinds and LOAs < 16
            a[5] = float(f.styleClass);
            a[6] = f.baseM; // ground height under the feature
            a[7] = 0.0f;
        }
        features = gl::Texture();
        features.image2D(GL_RGBA32F, kFeatureTexWidth, rows, GL_RGBA, GL_FLOAT, data.data());
        features.setFilter(GL_NEAREST, GL_NEAREST);
        features.setWrap(GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);

        // Deformation texture (identity) and the centre grid for zone queries.
        deformRows = std::max(1, int(maxId + 1 + kFeatureTexWidth - 1) / kFeatureTexWidth);
        deform.assign(std::size_t(deformRows) * kFeatureTexWidth * 4, 0.0f);
        for (std::size_t i = 0; i < deform.size(); i += 4) deform[i + 2] = 1.0f;
        deformTex = gl::Texture();
        deformTex.image2D(GL_RGBA32F, kFeatureTexWidth, deformRows, GL_RGBA, GL_FLOAT, deform.data());
        deformTex.setFilter(GL_NEAREST, GL_NEAREST);
        deformTex.setWrap(GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
        centre.assign(maxId + 1, glm::vec2(0.0f));
        kind.assign(maxId + 1, 0xFF);
        bounds.assign(maxId + 1, {0, 0, 0, 0});
        const auto& b = pack->manifest().origin.boundsM;
        gridX0 = float(b[0]), gridY0 = float(b[1]);
        gridCell = std::max(25.0f, float(std::max(b[2] - b[0], b[3] - b[1])) / 256.0f);
        gridW = std::max(1, int(float(b[2] - b[0]) / gridCell) + 1);
        gridH = std::max(1, int(float(b[3] - b[1]) / gridCell) + 1);
        grid.assign(std::size_t(gridW) * gridH, {});
        for (const pack::Feature& f : fs) {
            centre[f.id] = glm::vec2(0.5f * (f.boundsM[0] + f.boundsM[2]), 0.5f * (f.boundsM[1] + f.boundsM[3]));
            kind[f.id] = std::uint8_t(f.kind);
            bounds[f.id] = f.boundsM;
            // Only objects that the squeeze moves (buildings, woods, blocks) need the grid.
            if (f.kind != pack::FeatureKind::Building && f.kind != pack::FeatureKind::Wood && f.kind != pack::FeatureKind::Block)
                continue;
            const int gx = std::clamp(int((centre[f.id].x - gridX0) / gridCell), 0, gridW - 1);
            const int gy = std::clamp(int((centre[f.id].y - gridY0) / gridCell), 0, gridH - 1);
            grid[std::size_t(gy) * gridW + gx].push_back(f.id);
        }
        for (const pack::Landmark& l : pack->manifest().landmarks) landmarkById[l.featureId] = &l;
    }

    // Per-object transforms for this frame's active landmarks (thesis 4.5.2): landmarks scale
    // about their centroid and move by their offset; buildings and woods whose centre lies in a
    // zone move and shrink (translations averaged, scales multiplied over zones); blocks are
    // flagged for clipping (or squeezed like buildings when clipping is off).
    void updateDeformation() {
        int rowLo = deformRows, rowHi = -1;
        auto mark = [&](std::uint32_t id) {
            rowLo = std::min(rowLo, int(id) / kFeatureTexWidth);
            rowHi = std::max(rowHi, int(id) / kFeatureTexWidth);
        };
        for (std::uint32_t id : touched) {
            float* t = &deform[std::size_t(id) * 4];
            t[0] = t[1] = t[3] = 0.0f, t[2] = 1.0f;
            mark(id);
        }
        touched.clear();
        struct Acc {
            glm::vec2 sum{0.0f};
            float scale = 1.0f;
            int hits = 0;
            bool clip = false;
        };
        std::unordered_map<std::uint32_t, Acc> acc;
        for (const LandmarkState& l : active) {
            const glm::vec2 c = l.centreEnu + l.offsetM;
            const float zone = options.zeta * l.scale * l.radiusM;
            const int gx0 = std::clamp(int((c.x - zone - gridX0) / gridCell) - 1, 0, gridW - 1);
            const int gx1 = std::clamp(int((c.x + zone - gridX0) / gridCell) + 1, 0, gridW - 1);
            const int gy0 = std::clamp(int((c.y - zone - gridY0) / gridCell) - 1, 0, gridH - 1);
            const int gy1 = std::clamp(int((c.y + zone - gridY0) / gridCell) + 1, 0, gridH - 1);
            for (int gy = gy0; gy <= gy1; ++gy)
                for (int gx = gx0; gx <= gx1; ++gx)
                    for (std::uint32_t id : grid[std::size_t(gy) * gridW + gx]) {
                        if (kind[id] == std::uint8_t(pack::FeatureKind::Block) && options.clipBlocks) {
                            // A block whose bounds meet the zone may lose fragments to it.
                            const auto& b = bounds[id];
                            const glm::vec2 q(std::clamp(c.x, b[0], b[2]), std::clamp(c.y, b[1], b[3]));
                            if (glm::distance(q, c) < zone) acc[id].clip = true;
                            continue;
                        }
                        const Squeeze sq = landmarkSqueeze(centre[id] - c, l.radiusM, l.scale, options.zeta);
                        if (!sq.inside) continue;
                        Acc& a = acc[id];
                        a.sum += sq.translationM;
                        a.scale *= sq.scale;
                        a.hits++;
                    }
        }
        for (const auto& [id, a] : acc) {
            float* t = &deform[std::size_t(id) * 4];
            if (a.hits > 0) {
                const glm::vec2 tr = a.sum / float(a.hits);
                t[0] = tr.x, t[1] = tr.y, t[2] = a.scale;
            }
            t[3] = a.clip ? 1.0f : 0.0f;
            touched.push_back(id);
            mark(id);
        }
        for (const LandmarkState& l : active) {
            // p' = C + T + s (p - C) with T = (c0 - C)(1 - s) + o: scaled about the centroid c0,
            // though the shader scales about the feature centre C (its bounds centre).
            const std::uint32_t id = l.featureId;
            if (id >= centre.size()) continue;
            const glm::vec2 tr = (l.centreEnu - centre[id]) * (1.0f - l.scale) + l.offsetM;
            float* t = &deform[std::size_t(id) * 4];
            t[0] = tr.x, t[1] = tr.y, t[2] = l.scale, t[3] = 0.0f;
            touched.push_back(id);
            mark(id);
        }
        if (rowHi >= rowLo) {
            deformTex.bind(1);
            glTexSubImage2D(GL_TEXTURE_2D, 0, 0, rowLo, kFeatureTexWidth, rowHi - rowLo + 1, GL_RGBA, GL_FLOAT,
                            &deform[std::size_t(rowLo) * kFeatureTexWidth * 4]);
        }
    }

    void setUniforms(const gl::Program& p, int width, int height) {
        p.use();
        const glm::dmat4 vp = camera.viewProjection(double(width) / height);
        glUniformMatrix4fv(p.uniform("u_viewProj"), 1, GL_FALSE, glm::value_ptr(glm::mat4(vp)));
        glUniform3fv(p.uniform("u_eyeEnu"), 1, glm::value_ptr(glm::vec3(camera.eyeEnu)));
        const auto& loas = pack->manifest().loas;
        std::vector<float> ranges(kMaxLoas * 4, 0.0f);
        for (std::size_t k = 0; k < loas.size() && k < kMaxLoas; ++k) {
            auto r = range(std::uint32_t(k));
            std::copy(r.begin(), r.end(), ranges.begin() + long(k * 4));
        }
        glUniform4fv(p.uniform("u_loaRange"), kMaxLoas, ranges.data());
        glUniform1i(p.uniform("u_loaCount"), int(loas.size()));
        glUniform1i(p.uniform("u_transition"), options.transition == TransitionMode::Vertical ? 1 : 0);
        glUniform1i(p.uniform("u_snap"), options.snap ? 1 : 0);
        glUniform1i(p.uniform("u_colourByHeight"), options.colourByHeight ? 1 : 0);
        const Bend bd = bend();
        glUniform1i(p.uniform("u_bendEnabled"), bd.active() ? 1 : 0);
        glUniform3f(p.uniform("u_bendOrigin"), float(bd.originEnu.x), float(bd.originEnu.y), float(bd.originEnu.z));
        glUniform3f(p.uniform("u_bendForward"), float(bd.forwardEnu.x), float(bd.forwardEnu.y), float(bd.forwardEnu.z));
        glUniform4f(p.uniform("u_bendParams"), float(bd.s0M), float(bd.radiusM), float(bd.angleRad), float(bd.sigma));
        glUniform1i(p.uniform("u_features"), 0);
        features.bind(0);
        glUniform1i(p.uniform("u_deform"), 1);
        deformTex.bind(1);
        glUniform3fv(p.uniform("u_lightDirEnu"), 1, glm::value_ptr(glm::normalize(options.towardsLightEnu)));
        glUniform1f(p.uniform("u_ambient"), options.ambient);
        // Style (thesis-like tourist-map palette): by feature kind, roads by class.
        const glm::u8vec4 kinds[9] = {rgb(226, 214, 196), rgb(222, 206, 182), rgb(196, 84, 64),
                                      rgb(252, 252, 248), rgb(140, 185, 225), rgb(176, 214, 150),
                                      rgb(110, 160, 100), rgb(200, 190, 160), rgb(235, 232, 224)};
        const glm::u8vec4 roads[9] = {rgb(250, 250, 250), rgb(252, 252, 248), rgb(252, 248, 230),
                                      rgb(252, 240, 200), rgb(250, 215, 120), rgb(240, 160, 90),
                                      rgb(150, 150, 160), rgb(120, 170, 220), rgb(140, 185, 225)};
        float kc[36], rc[36];
        for (int i = 0; i < 9; ++i)
            for (int c = 0; c < 4; ++c) kc[i * 4 + c] = kinds[i][c] / 255.0f, rc[i * 4 + c] = roads[i][c] / 255.0f;
        glUniform4fv(p.uniform("u_kindColor"), 9, kc);
        glUniform4fv(p.uniform("u_roadColor"), 9, rc);
    }

    // Per frame (thesis 4.4–4.5): scale factors, the MaxLM most important landmarks in view,
    // displacement from last frame's offsets with a rate limit; the uniform block is uploaded
    // only when it changes.
    void updateLandmarks(int width, int height) {
        std::vector<std::pair<float, LandmarkState>> candidates;
        if (options.landmarks) {
            const auto planes = frustumPlanes(camera.viewProjection(double(width) / height));
            for (const pack::Landmark& l : pack->manifest().landmarks) {
                const glm::dvec3 c(l.centroidM[0], l.centroidM[1], 0.0);
                const float d = float(glm::distance(camera.eyeEnu, c));
                const float dStart = options.dStartOverrideM ? *options.dStartOverrideM : l.dStartM;
                const float dEnd = std::max(l.dEndM, dStart * 1.01f);
                const float eps = std::isinf(dEnd) ? options.epsilonFraction * dStart
                                                   : options.epsilonFraction * (dEnd - dStart);
                const float s = std::min(landmarkScale(d, dStart, dEnd, eps, options.breathing), options.maxScale);
                if (s <= 1.0001f) continue;
                // In view: the scaled landmark's bounding box, grown by its zone.
                const float zone = options.zeta * s * l.radiusM;
                const std::array<float, 6> box{l.centroidM[0] - zone, l.centroidM[1] - zone, 0.0f,
                                               l.centroidM[0] + zone, l.centroidM[1] + zone, l.heightM * s};
                if (!boxInFrustum(planes, box)) continue;
                LandmarkState st;
                st.featureId = l.featureId;
                st.centreEnu = glm::vec2(l.centroidM[0], l.centroidM[1]);
                st.radiusM = l.radiusM;
                st.scale = s;
                auto it = lastOffsets.find(l.featureId);
                if (it != lastOffsets.end()) st.offsetM = it->second;
                candidates.emplace_back(l.weight, st);
            }
        }
        std::stable_sort(candidates.begin(), candidates.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
        const std::size_t keep = std::min<std::size_t>(candidates.size(), std::size_t(std::clamp(options.maxLandmarks, 0, kMaxLandmarks)));
        active.clear();
        for (std::size_t i = 0; i < keep; ++i) active.push_back(candidates[i].second);
        DisplacementSettings ds;
        ds.zeta = options.zeta;
        float minStep = 1e30f;
        for (const auto& l : active) minStep = std::min(minStep, options.maxOffsetStep * l.scale * l.radiusM);
        ds.maxStepM = active.empty() ? 0.0f : std::max(minStep, 0.01f);
        resolveDisplacement(active, ds);
        lastOffsets.clear();
        for (const auto& l : active) lastOffsets[l.featureId] = l.offsetM;

        updateDeformation();
        LandmarkBlock b{};
        for (std::size_t k = 0; k < active.size(); ++k) {
            const LandmarkState& l = active[k];
            const glm::vec2 c = l.centreEnu + l.offsetM;
            b.centre[k][0] = c.x, b.centre[k][1] = c.y, b.centre[k][2] = l.radiusM, b.centre[k][3] = l.scale;
        }
        b.count[0] = int(active.size());
        b.count[1] = options.clipBlocks ? 1 : 0;
        b.params[0] = options.zeta;
        if (!uploadedValid || std::memcmp(&b, &uploaded, sizeof b) != 0) {
            landmarkUbo.setData(&b, sizeof b, GL_DYNAMIC_DRAW);
            uploaded = b;
            uploadedValid = true;
        }
        glBindBufferBase(GL_UNIFORM_BUFFER, gl::kUboLandmarks, landmarkUbo.id());
    }

    // Frustum test of a tile's box after the bend: 18 points of the box (3 along each ground
    // axis, bottom and top) bent, then their bounding box tested. The arc between samples
    // bulges by at most R(1 - cos(dθ/2)), a few metres, which the box's slack absorbs.
    static bool bentBoxInFrustum(const std::array<Plane, 6>& planes, const std::array<float, 6>& b, const Bend& bend) {
        if (!bend.active()) return boxInFrustum(planes, b);
        const float inf = std::numeric_limits<float>::infinity();
        std::array<float, 6> out{inf, inf, inf, -inf, -inf, -inf};
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                for (int k = 0; k < 2; ++k) {
                    const glm::dvec3 p(b[0] + (b[3] - b[0]) * i * 0.5, b[1] + (b[4] - b[1]) * j * 0.5, k ? b[5] : b[2]);
                    const glm::dvec3 q = bendPoint(bend, p);
                    for (int a = 0; a < 3; ++a) out[a] = std::min(out[a], float(q[a])), out[a + 3] = std::max(out[a + 3], float(q[a]));
                }
        for (int a = 0; a < 3; ++a) out[a] -= 5.0f, out[a + 3] += 5.0f;
        return boxInFrustum(planes, out);
    }

    struct Visible {
        std::uint32_t tile;
        double minD, maxD;
        const GpuTile* gpu;
    };

    // Tiles in the frustum whose distance interval meets their LOA's range.
    std::vector<Visible> collect(int width, int height, FrameStats& st) {
        const auto& m = pack->manifest();
        const auto planes = frustumPlanes(camera.viewProjection(double(width) / height));
        const Bend bd = bend();
        std::vector<Visible> out;
        for (std::uint32_t i = 0; i < m.tiles.size(); ++i) {
            const pack::TileEntry& t = m.tiles[i];
            if (t.loa == pack::kTerrainLoa || t.loa >= m.loas.size()) continue;
            if (!bentBoxInFrustum(planes, t.boundsM, bd)) continue;
            // Feature distances are measured to ground centres inside the tile's footprint.
            const glm::dvec3 e = camera.eyeEnu;
            const glm::dvec3 nearest(std::clamp(e.x, double(t.boundsM[0]), double(t.boundsM[3])),
                                     std::clamp(e.y, double(t.boundsM[1]), double(t.boundsM[4])), 0.0);
            const double far = std::hypot(std::max(std::abs(e.x - t.boundsM[0]), std::abs(e.x - t.boundsM[3])),
                                          std::max(std::abs(e.y - t.boundsM[1]), std::abs(e.y - t.boundsM[4])), e.z);
            const double near = glm::distance(e, nearest);
            const auto r = range(t.loa);
            if (far < r[0] || near > r[3]) continue;
            if (cache->hasFailed(i)) continue;
            ++st.tilesNeeded;
            const GpuTile* g = cache->request(i, frame);
            if (g) out.push_back({i, near, far, g});
        }
        return out;
    }

    void draw(const gl::Program& p, const std::vector<Visible>& tiles, FrameStats& st) {
        const GLint tileLoa = p.uniform("u_tileLoa");
        for (const Visible& v : tiles) {
            glUniform1i(tileLoa, int(pack->manifest().tiles[v.tile].loa));
            v.gpu->vao.bind();
            glDrawElements(GL_TRIANGLES, v.gpu->indexCount, GL_UNSIGNED_INT, nullptr);
            st.drawCalls++;
            st.triangles += std::uint64_t(v.gpu->indexCount / 3);
        }
        glBindVertexArray(0);
    }

    FrameStats frameCommon(int width, int height, std::vector<Visible>& tiles) {
        FrameStats st;
        ++frame;
        cache->uploadPending(frame, options.maxUploadsPerFrame);
        updateLandmarks(width, height);
        st.activeLandmarks = std::uint32_t(active.size());
        tiles = collect(width, height, st);
        st.tilesResident = std::uint32_t(tiles.size());
        terrainSel = {};
        if (!terrainRoots.empty()) {
            const auto planes = frustumPlanes(camera.viewProjection(double(width) / height));
            const Bend bd = bend();
            const std::uint32_t before = st.tilesNeeded;
            for (std::uint32_t r : terrainRoots) selectTerrain(r, planes, bd, height, terrainSel.tiles, terrainSel.idx, st);
            (void)before;
            st.tilesResident += std::uint32_t(terrainSel.tiles.size());
        }
        st.tilesFailed = cache->failedCount();
        st.gpuBytes = cache->gpuBytes();
        st.cpuBytes = cache->cpuBytes();
        st.complete = st.tilesResident == st.tilesNeeded;
        return st;
    }

    FrameStats renderColour(int width, int height) {
        std::vector<Visible> tiles;
        FrameStats st = frameCommon(width, height, tiles);
        gl::beginOpaqueFrame(width, height, options.clearColor);
        drawTerrain(terrainProgram, terrainSel.tiles, terrainSel.idx, width, height, st);
        setUniforms(program, width, height);
        // Pass 1: everything at full contribution, opaque, front to back (early depth reject).
        std::sort(tiles.begin(), tiles.end(), [](const Visible& a, const Visible& b) { return a.minD < b.minD; });
        glUniform1i(program.uniform("u_blendPass"), 0);
        glDisable(GL_BLEND);
        draw(program, tiles, st);
        // Pass 2: translucent fragments of LOAs in transition, back to front, no depth writes,
        // so fading items blend over the opaque scene. Only tiles whose distance interval
        // meets a blend zone of their LOA take part.
        if (options.transition == TransitionMode::Alpha && !options.snap) {
            std::vector<Visible> blending;
            for (const Visible& v : tiles) {
                const auto r = range(pack->manifest().tiles[v.tile].loa);
                const bool rising = v.maxD >= r[0] && v.minD <= r[1] && r[1] > r[0];
                const bool falling = v.maxD >= r[2] && v.minD <= r[3] && r[3] > r[2];
                if (rising || falling) blending.push_back(v);
            }
            std::sort(blending.begin(), blending.end(), [](const Visible& a, const Visible& b) { return a.maxD > b.maxD; });
            glUniform1i(program.uniform("u_blendPass"), 1);
            glEnable(GL_BLEND);
            glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
            glDepthMask(GL_FALSE);
            draw(program, blending, st);
            glDepthMask(GL_TRUE);
            glDisable(GL_BLEND);
        }
        LOAMAP_GL_CHECK("MapRenderer::render");
        return st;
    }

    void ensureIdTarget(int width, int height) {
        if (idWidth == width && idHeight == height && idFbo) return;
        idFbo = gl::Framebuffer();
        idColor = gl::Renderbuffer(GL_RGBA8, width, height);
        idDepth = gl::Renderbuffer(GL_DEPTH_COMPONENT24, width, height);
        idFbo.attach(GL_COLOR_ATTACHMENT0, idColor);
        idFbo.attach(GL_DEPTH_ATTACHMENT, idDepth);
        idWidth = width;
        idHeight = height;
    }

    // Draws the id pass into the internal target; restores the caller's framebuffer.
    void renderIdPass(int width, int height, bool waitForTiles) {
        GLint previous = 0;
        glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
        ensureIdTarget(width, height);
        for (int i = 0; i < 2000; ++i) {
            std::vector<Visible> tiles;
            FrameStats st = frameCommon(width, height, tiles);
            idFbo.bind();
            gl::beginOpaqueFrame(width, height, glm::vec4(0.0f)); // id 0 = nothing
            drawTerrain(terrainIdProgram, terrainSel.tiles, terrainSel.idx, width, height, st);
            setUniforms(idProgram, width, height);
            draw(idProgram, tiles, st);
            if (!waitForTiles || st.complete) break;
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
        glBindFramebuffer(GL_FRAMEBUFFER, GLuint(previous));
    }
};

MapRenderer::MapRenderer(std::unique_ptr<Impl> impl) : mImpl(std::move(impl)) {}
MapRenderer::~MapRenderer() = default;

Result<std::unique_ptr<MapRenderer>> MapRenderer::create(std::shared_ptr<const pack::PackReader> pack,
                                                         const MapOptions& options) {
    if (!pack) return fail(ErrorCode::InvalidArgument, "no pack");
    if (pack->manifest().loas.size() > kMaxLoas) return fail(ErrorCode::Unsupported, "more than 16 LOAs", pack->path());
    auto impl = std::make_unique<Impl>();
    impl->pack = std::move(pack);
    const struct {
        std::string_view name, vertex, fragment;
        gl::Program* out;
    } programs[] = {
        {shaders::map::kName, shaders::map::kVertex, shaders::map::kFragment, &impl->program},
        {shaders::map_ids::kName, shaders::map_ids::kVertex, shaders::map_ids::kFragment, &impl->idProgram},
        {shaders::terrain::kName, shaders::terrain::kVertex, shaders::terrain::kFragment, &impl->terrainProgram},
        {shaders::terrain_ids::kName, shaders::terrain_ids::kVertex, shaders::terrain_ids::kFragment, &impl->terrainIdProgram},
    };
    for (const auto& pr : programs) {
        Result<gl::Program> built = gl::Program::build(pr.name, pr.vertex, pr.fragment);
        if (!built) return tl::unexpected(built.error());
        pr.out->swap(*built);
    }
    for (const gl::Program* prog : {&impl->program, &impl->idProgram}) {
        const GLuint block = prog->uniformBlock("LandmarkBlock");
        if (block == GL_INVALID_INDEX) return fail(ErrorCode::Shader, "program lacks LandmarkBlock");
        glUniformBlockBinding(prog->id(), block, gl::kUboLandmarks);
    }
    impl->landmarkUbo = gl::Buffer(GL_UNIFORM_BUFFER);
    impl->indexTerrain();
    impl->uploadFeatures();
    impl->cache = std::make_unique<TileCache>(impl->pack, options.decodeThreads);
    impl->options.view = options.view; // the initial mode does not animate
    std::unique_ptr<MapRenderer> r(new MapRenderer(std::move(impl)));
    if (auto s = r->setOptions(options); !s) return tl::unexpected(s.error());
    // Default camera frames the whole pack.
    const auto& b = r->mImpl->pack->manifest().origin.boundsM;
    r->mImpl->camera = Camera::lookAt(glm::dvec3(0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3]), 0.0),
                                      1.1 * std::max(b[2] - b[0], b[3] - b[1]), 50.0, 0.0);
    return r;
}

Result<void> MapRenderer::setOptions(const MapOptions& o) {
    const std::size_t n = mImpl->pack->manifest().loas.size();
    if (!o.loaRangeOverrides.empty()) {
        if (o.loaRangeOverrides.size() != n)
            return fail(ErrorCode::InvalidArgument, "LOA range overrides: " + std::to_string(n) + " ranges needed");
        for (const auto& r : o.loaRangeOverrides)
            if (!(r[0] <= r[1] && r[1] <= r[2] && r[2] <= r[3]))
                return fail(ErrorCode::InvalidArgument, "LOA range overrides must be ordered d_start <= ... <= d_end");
    }
    if (o.decodeThreads < 1 || o.maxUploadsPerFrame < 1) return fail(ErrorCode::InvalidArgument, "thread and upload counts must be >= 1");
    if ((o.focusDistanceM && !(*o.focusDistanceM >= 0.0)) || (o.bendRadiusM && !(*o.bendRadiusM > 1.0)) ||
        (o.bendAngleDeg && !(*o.bendAngleDeg >= 0.0 && *o.bendAngleDeg <= 180.0)) || !(o.viewTransitionSeconds >= 0.0))
        return fail(ErrorCode::InvalidArgument, "view options: focus >= 0, radius > 1 m, angle 0..180 deg, transition >= 0 s");
    if (o.view != mImpl->options.view && mImpl->features) {
        // Switching modes animates from the bend in effect now.
        mImpl->bendFrom = mImpl->bend();
        mImpl->viewSwitch = std::chrono::steady_clock::now();
        mImpl->animating = true;
    }
    if (o.terrainLevels < 1 || o.terrainLevels > 10000 || (o.terrainStepM && !(*o.terrainStepM > 0.01)) ||
        !(o.gamma >= 0.0 && o.gamma <= 1.0) || !(o.gammaFarM > o.gammaNearM) || !(o.lensRadiusM >= 0.0) ||
        !(o.terrainPixelError > 0.1) || o.indexEvery < 0)
        return fail(ErrorCode::InvalidArgument, "terrain options: levels 1..10000, step > 0.01 m, gamma 0..1, far > near");
    if (o.maxLandmarks < 0 || o.maxLandmarks > kMaxLandmarks)
        return fail(ErrorCode::InvalidArgument, "maxLandmarks must be 0..64");
    if (!(o.zeta > 1.0f) || !(o.epsilonFraction >= 0.0f && o.epsilonFraction <= 0.5f) || !(o.breathing >= 0.0f && o.breathing < 1.0f) ||
        (o.dStartOverrideM && !(*o.dStartOverrideM > 0.0f)) || !(o.maxScale >= 1.0f))
        return fail(ErrorCode::InvalidArgument, "landmark options: zeta > 1, epsilon 0..0.5, breathing 0..1, d_start > 0");
    mImpl->options = o;
    mImpl->cache->setBudgets(o.gpuBudgetBytes, o.cpuBudgetBytes);
    return {};
}

const MapOptions& MapRenderer::options() const noexcept { return mImpl->options; }
void MapRenderer::setCamera(const Camera& camera) { mImpl->camera = camera; }
const Camera& MapRenderer::camera() const noexcept { return mImpl->camera; }
void MapRenderer::setTileErrorCallback(TileErrorCallback cb) { mImpl->cache->setErrorCallback(std::move(cb)); }
const pack::Manifest& MapRenderer::manifest() const noexcept { return mImpl->pack->manifest(); }
const std::vector<LandmarkState>& MapRenderer::activeLandmarks() const noexcept { return mImpl->active; }
Bend MapRenderer::currentBend() const { return mImpl->bend(); }
std::array<float, 4> MapRenderer::loaRange(std::uint32_t loa) const { return mImpl->range(loa); }

FrameStats MapRenderer::render(int width, int height) { return mImpl->renderColour(width, height); }

FrameStats MapRenderer::renderComplete(int width, int height, int maxFrames) {
    FrameStats st;
    GLint fbo = 0;
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &fbo);
    for (int i = 0; i < maxFrames; ++i) {
        glBindFramebuffer(GL_FRAMEBUFFER, GLuint(fbo));
        st = render(width, height);
        if (st.complete && !mImpl->cache->busy()) break;
        if (!st.complete) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return st;
}

std::uint32_t MapRenderer::pick(int x, int y, int width, int height) {
    if (x < 0 || y < 0 || x >= width || y >= height) return 0;
    mImpl->renderIdPass(width, height, true);
    GLint previous = 0;
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
    mImpl->idFbo.bind(GL_READ_FRAMEBUFFER);
    std::uint8_t px[4] = {0, 0, 0, 0};
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(x, height - 1 - y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glBindFramebuffer(GL_FRAMEBUFFER, GLuint(previous));
    return (std::uint32_t(px[0]) << 16) | (std::uint32_t(px[1]) << 8) | px[2];
}

std::vector<std::uint8_t> MapRenderer::renderIds(int width, int height) {
    mImpl->renderIdPass(width, height, true);
    GLint previous = 0;
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
    mImpl->idFbo.bind(GL_READ_FRAMEBUFFER);
    std::vector<std::uint8_t> px(std::size_t(width) * height * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    glBindFramebuffer(GL_FRAMEBUFFER, GLuint(previous));
    const std::size_t row = std::size_t(width) * 4;
    std::vector<std::uint8_t> flipped(px.size());
    for (int r = 0; r < height; ++r) std::copy_n(px.data() + std::size_t(height - 1 - r) * row, row, flipped.data() + std::size_t(r) * row);
    return flipped;
}

} // namespace loamap
