// SPDX-License-Identifier: MIT
// loamap-render: headless snapshots through the same path as the render tests.
#include "common/Headless.h"
#include "common/HttpSource.h"
#include "common/RouteArgs.h"
#include "common/StyleDoc.h"
#include "common/ViewArgs.h"

#include <loamap/Args.h>
#include <loamap/FileIo.h>
#include <loamap/Geodesy.h>
#include <loamap/MapRenderer.h>
#include <loamap/Names.h>
#include <loamap/Route.h>
#include <loamap/testing/RendererInspector.h>
#include <loamap/testing/TestScenes.h>
#include <loamap/testing/Tiles.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

using namespace loamap;
using loamap::testing::DrawnLabel;
using loamap::testing::inspect;

namespace {

constexpr const char *kUsage =
    "usage: loamap-render (PACK.loapack | URL | box) [PACK ...] -o out.png [--width W]\n"
    "         [--height H] [--look-at X,Y | --center LAT,LON] [--distance M] [--pitch DEG]\n"
    "         [--heading DEG]\n"
    "         [--transition alpha|vertical] [--snap] [--colour-by-height] [--loa N]\n"
    "         [--landmarks on|off] [--d-start M] [--max-landmarks N] [--breathing B]\n"
    "         [--clip-blocks on|off] [--cages on|off] [--view perspective|birdseye|pedestrian]\n"
    "         [--depth-cues off|contact|shadows] (sun shadows and the contact shade)\n"
    "         [--drape on|off] (stepped terrain: roads and areas on the steps)\n"
    "         [--bend-angle DEG] [--bend-radius M] [--focus-distance M]\n"
    "         [--terrain smooth|stepped] [--levels N | --step-m H] [--gamma G]\n"
    "         [--gamma-mode global|distance|lens] [--lens X,Y,R] [--index-every K]\n"
    "         [--terrain-style shaded|hypsometric|tinted|tanaka]\n"
    "         [--ids ids.png]\n"
    "         [--route FILE.geojson | --route-from LAT,LON --route-to LAT,LON [--walk]]\n"
    "         [--route-json FILE] [--corridor on|off] [--corridor-m M] [--choremes on|off]\n"
    "         [--location LAT,LON[,HEADING[,ACCURACY]]] [--follow off|north-up|course-up]\n"
    "         [--detail-lens X,Y,R[,LOA]] [--camera-lens R] [--lens-soft M]\n"
    "         [--lens-cut feature|fragment] [--lod-reference eye|focus]\n"
    "         [--labels on|off] [--label-size PX] [--pixel-ratio R] [--labels-json FILE]\n"
    "         [--landmarks-json FILE]\n"
    "         [--pois on|off] [--no-attribution] [--marker LAT,LON [--marker-text T]]\n"
    "         [--path FILE|orbit] [--frames N] [--style FILE|day|night] [--style-doc]\n"
    "         [--settled]\n"
    "  X,Y are local metres (x east, y north) as in loamap-inspect --json; --distance is metres\n"
    "  from the camera to the look-at point; --pitch 0 = horizontal, 90 = straight down;\n"
    "  --heading 0 = north, clockwise. Defaults frame the whole pack.\n"
    "  PACK ...    more packs shown with the first in one frame (neighbouring regions made\n"
    "              with loamap-pack --bbox); X,Y and routes are in the first one's frame\n"
    "  --center LAT,LON  the look-at point in degrees: the same for any set of packs\n"
    "  URL         http://.../x.loapack: streamed, the manifest first, then the tiles the\n"
    "              view needs by HTTP range requests (LOAMAP_HTTP_CACHE, _ATTEMPTS, _TIMEOUT_S)\n"
    "  --settled   draw until the map is at rest (landmarks and labels still), not only\n"
    "              complete: the same picture however the tiles arrive\n"
    "  --loa N     draw only LOA N at every distance (0 = the buildings)\n"
    "  --ids F     also write the id buffer: RGB = 24-bit feature id (R high byte), 0 = nothing\n"
    "  --sheet     one picture: perspective | bird's-eye | pedestrian (columns), landmark\n"
    "              enhancement on (top row) and off (bottom row), each W x H\n"
    "  --route F   draw the GeoJSON LineString (lon, lat) in F as the route, with its corridor\n"
    "              (LOA0 within --corridor-m, 40 m, of it) and a destination lens (80 m)\n"
    "  --route-from/--route-to  the shortest route on the pack's roads (by car, one-way\n"
    "              respected; --walk ignores one-way and takes paths), drawn the same way\n"
    "  --choremes on  far out, the route as its schematic (legs at multiples of 45 deg);\n"
    "              --route-json then also writes choreme_points_m, its corners and legs\n"
    "  --detail-lens X,Y,R[,LOA]  LOA (0) within R m of X,Y; --camera-lens R: LOA0 within R m\n"
    "              of the look-at point; --lens-soft M: their soft edge\n"
    "  --lod-reference focus  LOA distances from the look-at point instead of the eye\n"
    "  --marker LAT,LON  a red pin there (an app's marker), --marker-text under it\n"
    "  --pois off  no points of interest; --no-attribution: the sources' notices are not drawn\n"
    "              in the corner (a picture shown to anyone must carry them)\n"
    "  --style S   the look: a style document (docs/style.md) or a built-in style, day or\n"
    "              night; the other options apply over it\n"
    "  --style-doc print docs/style.md (every option key) and exit\n"
    "  --path F    fly-through: F holds one 'X Y DISTANCE PITCH HEADING' per line ('orbit':\n"
    "              --frames views around the look-at point; 'landmark': flying out from the\n"
    "              tallest landmark with a finite interval, d_start / 2 to 1.2 d_end, at the\n"
    "              given pitch and heading); writes OUT_0000.png, ...\n";

// Parses a camera path file, or generates an orbit or a landmark fly-out.
Result<std::vector<Camera>> cameraPath(const std::string &spec, const Camera &base, int frames,
                                       const pack::Manifest *manifest) {
    std::vector<Camera> path;
    if (spec == "orbit") {
        for (int i = 0; i < frames; ++i)
            path.push_back(base.orbit(360.0 * i / frames));
        return path;
    }
    if (spec == "landmark") {
        if (!manifest) return fail(ErrorCode::InvalidArgument, "--path landmark needs a pack");
        const pack::Landmark *tallest = nullptr;
        for (const pack::Landmark &l : manifest->landmarks)
            if (std::isfinite(l.dEndM) && l.dEndM > l.dStartM && l.dStartM > 0.0f &&
                (!tallest || l.heightM > tallest->heightM))
                tallest = &l;
        if (!tallest)
            return fail(ErrorCode::InvalidArgument,
                        "--path landmark: no landmark with an interval");
        const double d0 = 0.5 * tallest->dStartM, d1 = 1.2 * tallest->dEndM;
        const glm::dvec3 at(tallest->centroidM[0], tallest->centroidM[1], 0.0);
        for (int i = 0; i < frames; ++i) {
            const double t = frames > 1 ? double(i) / (frames - 1) : 0.0;
            path.push_back(
                Camera::lookAt(at, d0 * std::pow(d1 / d0, t), base.pitchDeg(), base.headingDeg()));
        }
        return path;
    }
    std::ifstream in(spec);
    if (!in) return fail(ErrorCode::Io, "cannot open camera path", spec);
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
        ++n;
        if (line.empty() || line[0] == '#') continue;
        std::istringstream ss(line);
        double x, y, d, p, h;
        if (!(ss >> x >> y >> d >> p >> h) || d <= 0)
            return fail(ErrorCode::BadFormat,
                        "line " + std::to_string(n) + ": expected X Y DISTANCE PITCH HEADING",
                        spec);
        path.push_back(Camera::lookAt(glm::dvec3(x, y, 0.0), d, p, h));
    }
    if (path.empty()) return fail(ErrorCode::BadFormat, "no camera positions", spec);
    return path;
}

// The labels of the last frame: [{"text", "kind", "opacity", "bbox_px", "glyphs_px",
// "angles_deg"}, ...], pixels, y down; angles of each glyph's baseline from +x.
// A landmark's footprint: the outline of the faces of feature `id` that look up, in the LOA0
// tiles whose box holds `near` (the longest ring where there are several).
std::vector<glm::vec2> footprintOf(const pack::PackReader &pack, std::uint32_t id, glm::vec2 near) {
    const pack::Manifest &m = pack.manifest();
    for (std::size_t i = 0; i < m.tiles.size(); ++i) {
        const pack::TileEntry &t = m.tiles[i];
        if (t.loa != 0 || near.x < t.boundsM[0] || near.y < t.boundsM[1] || near.x > t.boundsM[3] ||
            near.y > t.boundsM[4])
            continue;
        auto blob = pack.tileBlob(i);
        auto mesh =
            blob ? testing::decodeTile(*blob) : Result<TileMesh>(fail(ErrorCode::BadFormat, ""));
        if (!mesh) continue;
        // Directed edges of the upward faces; an edge met both ways is inside: the rest is the
        // outline (keys on a millimetre grid, the same point in every triangle).
        auto key = [](glm::vec3 p) {
            return std::pair{std::llround(p.x * 1000.0), std::llround(p.y * 1000.0)};
        };
        std::map<std::pair<std::pair<long long, long long>, std::pair<long long, long long>>, int>
            edges;
        std::map<std::pair<long long, long long>, glm::vec2> at;
        for (std::size_t k = 0; k + 2 < mesh->indices.size(); k += 3) {
            const std::uint32_t a = mesh->indices[k];
            if (mesh->featureIds[a] != id || mesh->normals[a].z < 0.5f) continue;
            for (int e = 0; e < 3; ++e) {
                const glm::vec3 p = mesh->positions[mesh->indices[k + std::size_t(e)]];
                const glm::vec3 q = mesh->positions[mesh->indices[k + std::size_t((e + 1) % 3)]];
                at[key(p)] = glm::vec2(p);
                if (key(p) == key(q)) continue;
                if (auto back = edges.find({key(q), key(p)}); back != edges.end()) {
                    if (--back->second == 0) edges.erase(back);
                } else {
                    ++edges[{key(p), key(q)}];
                }
            }
        }
        std::map<std::pair<long long, long long>, std::pair<long long, long long>> next;
        for (const auto &[e, n] : edges)
            next[e.first] = e.second;
        std::vector<glm::vec2> best;
        while (!next.empty()) {
            std::vector<glm::vec2> ring;
            auto k = next.begin()->first;
            for (auto it = next.find(k); it != next.end(); it = next.find(k)) {
                ring.push_back(at[k]);
                k = it->second;
                next.erase(it);
            }
            if (ring.size() > best.size()) best = std::move(ring);
        }
        if (best.size() >= 3) return best;
    }
    return {};
}

// Every landmark drawn in the last frame: its feature id, scale, displacement and footprint
// after both (scaled about its centroid, then moved; pack metres), as the shader draws it.
Result<void> writeLandmarksJson(const std::string &path, const pack::PackReader &pack,
                                const std::vector<LandmarkState> &landmarks) {
    std::string json = "[";
    char buf[96];
    for (std::size_t i = 0; i < landmarks.size(); ++i) {
        const LandmarkState &l = landmarks[i];
        std::snprintf(buf, sizeof buf, "{\"id\": %u, \"scale\": %.4f, \"offset_m\": [%.2f, %.2f], ",
                      l.featureId, l.scale, l.offsetM.x, l.offsetM.y);
        json += std::string(i ? ",\n " : "\n ") + buf + "\"footprint_m\": [";
        const auto ring = footprintOf(pack, l.featureId, l.centreEnu);
        for (std::size_t k = 0; k < ring.size(); ++k) {
            const glm::vec2 p = l.centreEnu + l.offsetM + l.scale * (ring[k] - l.centreEnu);
            std::snprintf(buf, sizeof buf, "%s[%.2f, %.2f]", k ? ", " : "", p.x, p.y);
            json += buf;
        }
        json += "]}";
    }
    json += "\n]\n";
    return writeFileAtomically(
        path, std::span(reinterpret_cast<const std::uint8_t *>(json.data()), json.size()));
}

Result<void> writeLabelsJson(const std::string &path, const std::vector<DrawnLabel> &labels) {
    std::string json = "[";
    auto box = [](const std::array<float, 4> &b) {
        char buf[96];
        std::snprintf(buf, sizeof buf, "[%.1f, %.1f, %.1f, %.1f]", b[0], b[1], b[2], b[3]);
        return std::string(buf);
    };
    for (std::size_t i = 0; i < labels.size(); ++i) {
        const DrawnLabel &l = labels[i];
        std::string text;
        for (char c : l.text) {
            if (c == '"' || c == '\\') text += '\\';
            if (std::uint8_t(c) >= 0x20) text += c;
        }
        json += std::string(i ? ",\n " : "\n ") + "{\"text\": \"" + text + "\", \"kind\": \"" +
                l.kindName + "\", \"opacity\": " + std::to_string(l.opacity) +
                ", \"bbox_px\": " + box(l.bboxPx) + ", \"glyphs_px\": [";
        for (std::size_t g = 0; g < l.glyphsPx.size(); ++g)
            json += (g ? ", " : "") + box(l.glyphsPx[g]);
        json += "], \"angles_deg\": [";
        for (std::size_t g = 0; g < l.glyphAnglesDeg.size(); ++g) {
            char a[32];
            std::snprintf(a, sizeof a, "%s%.1f", g ? ", " : "", l.glyphAnglesDeg[g]);
            json += a;
        }
        json += "]";
        if (l.poi != 0xFFFFFFFFu)
            json += ", \"poi\": " + std::to_string(l.poi) + ", \"category\": \"" + l.category +
                    "\", \"icon_px\": " + box(l.iconPx);
        if (l.marker != 0xFFFFFFFFu)
            json += ", \"marker\": " + std::to_string(l.marker) + ", \"icon_px\": " + box(l.iconPx);
        json += "}";
    }
    json += "\n]\n";
    return writeFileAtomically(
        path, std::span(reinterpret_cast<const std::uint8_t *>(json.data()), json.size()));
}

std::string numbered(const std::string &output, int i) {
    const auto dot = output.rfind(".png");
    const std::string stem = dot == std::string::npos ? output : output.substr(0, dot);
    char buf[16];
    std::snprintf(buf, sizeof buf, "_%04d.png", i);
    return stem + buf;
}

Result<int> run(int argc, char **argv) {
    auto args = tools::Args::parse(
        argc, argv,
        tools::withRouteOptions(tools::withViewOptions(
            {"output", "ids", "path", "frames", "labels-json", "landmarks-json"})),
        tools::withRouteFlags(tools::withViewFlags({"help", "sheet", "style-doc", "settled"})));
    if (!args) return tl::unexpected(args.error());
    if (args->has("help")) {
        std::fputs(kUsage, stdout);
        return 0;
    }
    if (args->has("style-doc")) { // docs/style.md
        std::fputs(tools::styleMarkdown().c_str(), stdout);
        return 0;
    }
    if (args->positionals().empty())
        return fail(ErrorCode::InvalidArgument,
                    "expected a pack (or several) or a built-in scene\n" + std::string(kUsage));
    auto output = args->get("output");
    if (!output || output->empty()) return fail(ErrorCode::InvalidArgument, "missing -o out.png");
    const std::string &input = args->positionals()[0];

    MeshData builtin;
    std::shared_ptr<const pack::PackReader> pack;
    if (!scenes::builtinScene(input, builtin)) {
        auto r = tools::openPack(input); // a file, or a URL streamed over HTTP
        if (!r) return tl::unexpected(r.error());
        pack = std::move(*r);
    }
    // More packs: shown with the first in one frame (neighbouring regions).
    std::vector<std::shared_ptr<const pack::PackReader>> more;
    for (std::size_t i = 1; i < args->positionals().size(); ++i) {
        if (!pack) return fail(ErrorCode::InvalidArgument, "a built-in scene takes no packs");
        auto r = tools::openPack(args->positionals()[i]);
        if (!r) return tl::unexpected(r.error());
        more.push_back(std::move(*r));
    }
    std::optional<Route> route;
    for (const char *name : {"route", "route-from", "route-to", "detail-lens", "camera-lens",
                             "location", "follow", "marker"})
        if (args->has(name) && !pack)
            return fail(ErrorCode::InvalidArgument, std::string("--") + name + " needs a pack");
    auto view = tools::parseView(*args, pack ? &pack->manifest() : nullptr);
    if (!view) return tl::unexpected(view.error());

    auto made = tools::Headless::forProcess(view->width, view->height);
    if (!made) return tl::unexpected(made.error());
    tools::Headless *headless = *made;
    std::vector<Camera> cameras = {view->camera};
    if (auto spec = args->get("path")) {
        auto frames = args->integer("frames", 36);
        if (!frames || *frames < 1 || *frames > 100000)
            return fail(ErrorCode::InvalidArgument, "--frames must be 1..100000");
        auto p = cameraPath(*spec, view->camera, *frames, pack ? &pack->manifest() : nullptr);
        if (!p) return tl::unexpected(p.error());
        cameras = std::move(*p);
    }

    int badTiles = 0;
    std::unique_ptr<MapRenderer> map;
    if (pack) {
        auto m = MapRenderer::create(pack, view->options);
        if (!m) return tl::unexpected(m.error());
        map = std::move(*m);
        for (auto &p : more)
            if (auto added = map->addPack(p); !added) return tl::unexpected(added.error());
        auto r = tools::routeFromArgs(*args, *map); // on every pack's roads, joined
        if (!r) return tl::unexpected(r.error());
        route = std::move(*r);
        if (auto ok = tools::applyRouteAndLenses(*args, route, *map); !ok)
            return tl::unexpected(ok.error());
        auto followed =
            tools::followCamera(*args, *map, cameras.front(), view->width, view->height);
        if (!followed) return tl::unexpected(followed.error());
        if (args->has("follow")) cameras = {*followed};
        map->setTileErrorCallback([&](std::uint32_t, const Error &e) {
            std::fprintf(stderr, "loamap-render: skipping bad tile: %s\n", e.describe().c_str());
            ++badTiles;
        });
    } else {
        headless->renderer->addMesh(builtin);
    }
    if (args->has("sheet")) {
        if (!map) return fail(ErrorCode::InvalidArgument, "--sheet needs a pack");
        const int W = view->width, H = view->height;
        tools::Image sheet{3 * W, 2 * H, std::vector<std::uint8_t>(std::size_t(6) * W * H * 4, 0)};
        int col = 0;
        for (ViewMode mode : {ViewMode::Perspective, ViewMode::BirdsEye, ViewMode::Pedestrian}) {
            for (int row = 0; row < 2; ++row) {
                MapOptions o = view->options;
                o.view.mode = mode;
                o.view.transitionSeconds = 0.0;
                o.landmarks.enabled = row == 0;
                auto m = MapRenderer::create(pack, o);
                if (!m) return tl::unexpected(m.error());
                if (auto ok = tools::applyRouteAndLenses(*args, route, **m); !ok)
                    return tl::unexpected(ok.error());
                (*m)->setCamera(cameras.front());
                headless->context.bindTarget();
                inspect(**m).renderComplete(W, H);
                const auto px = headless->context.readRgba();
                for (int y = 0; y < H; ++y)
                    std::copy_n(px.data() + std::size_t(y) * W * 4, std::size_t(W) * 4,
                                sheet.rgba.data() +
                                    (std::size_t(row * H + y) * 3 * W + std::size_t(col) * W) * 4);
            }
            ++col;
        }
        if (auto w = tools::writePng(*output, sheet); !w) return tl::unexpected(w.error());
        std::fprintf(stderr, "loamap-render: view sheet -> %s\n", output->c_str());
        return badTiles ? fail(ErrorCode::Checksum, "bad tiles were skipped", input)
                        : Result<int>(0);
    }
    for (std::size_t i = 0; i < cameras.size(); ++i) {
        const std::string out = cameras.size() > 1 ? numbered(*output, int(i)) : *output;
        tools::Image image;
        if (map) {
            map->setCamera(cameras[i]);
            headless->context.bindTarget();
            if (args->has("settled"))
                inspect(*map).renderSettled(view->width, view->height);
            else
                inspect(*map).renderComplete(view->width, view->height);
            image = {view->width, view->height, headless->context.readRgba()};
        } else {
            image = headless->renderFrame(cameras[i]);
        }
        if (auto w = tools::writePng(out, image); !w) return tl::unexpected(w.error());
        if (i == 0 || i + 1 == cameras.size())
            std::fprintf(stderr, "loamap-render: %s (%dx%d, %s via EGL %s) -> %s\n", input.c_str(),
                         view->width, view->height, headless->context.rendererString().c_str(),
                         platform::eglPlatformName(headless->context.platform()), out.c_str());
    }
    if (auto path = args->get("labels-json")) {
        if (!map) return fail(ErrorCode::InvalidArgument, "--labels-json needs a pack");
        if (auto w = writeLabelsJson(*path, inspect(*map).drawnLabels()); !w)
            return tl::unexpected(w.error());
    }
    if (auto path = args->get("landmarks-json")) {
        if (!map) return fail(ErrorCode::InvalidArgument, "--landmarks-json needs a pack");
        if (auto w = writeLandmarksJson(*path, *pack, inspect(*map).activeLandmarks()); !w)
            return tl::unexpected(w.error());
    }
    if (auto ids = args->get("ids")) {
        if (!map) return fail(ErrorCode::InvalidArgument, "--ids needs a pack");
        map->setCamera(cameras.front());
        tools::Image image{view->width, view->height,
                           inspect(*map).renderIds(view->width, view->height)};
        if (auto w = tools::writePng(*ids, image); !w) return tl::unexpected(w.error());
    }
    if (badTiles > 0)
        return fail(ErrorCode::Checksum,
                    std::to_string(badTiles) + " tile(s) failed validation and were skipped",
                    input);
    return 0;
}

} // namespace

int main(int argc, char **argv) { return tools::runTool("loamap-render", run, argc, argv); }
