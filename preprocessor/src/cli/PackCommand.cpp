// SPDX-License-Identifier: MIT
#include "cli/PackCommand.h"

#include "tiles/codec/MeshEncoders.h"

#include <loamap/Args.h>
#include <loamap/FileIo.h>
#include <loamap/pack/PackReader.h>
#include <loamap/pack/Quality.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <set>
#include <unistd.h>

namespace loamap::prep {

namespace {

// Every option of loamap-pack and loamap-pack-mpi, spelled once: the parser's names, --help and
// docs/cli.md (--help-markdown) all come from this table (a ctest compares docs/cli.md with it).
struct OptionSpec {
    const char *name;  ///< without the leading "--"
    const char *value; ///< the value's placeholder; null for a flag
    const char *help;  ///< one sentence; the default in parentheses
};

constexpr OptionSpec kOptions[] = {
    {"output", "OUT.loapack", "the pack to write, atomically (also -o)"},
    {"dem", "FILE", "terrain from a DEM (GeoTIFF, SRTM .hgt, ESRI ASCII, any CRS)"},
    {"terrain-spacing", "M", "terrain grid spacing in metres (30)"},
    {"bbox", "LON0,LAT0,LON1,LAT1", "clip to a geographic box"},
    {"cut-context", "M",
     "with --bbox: read this far beyond the box for the cells the cut splits (1000; 0: the "
     "cut bounds the cells)"},
    {"k", "K", "landmark threshold |h - mean| > K sigma (1.5)"},
    {"opening-radius", "M", "morphological opening radius (3)"},
    {"built-up-threshold", "R", "sparse-cell rule threshold (0.15)"},
    {"closing-radius", "M", "closing radius for sparse cells (8, grows per LOA)"},
    {"default-height", "M", "height when a building has no tags (9)"},
    {"landmarks-file", "FILE", "extra landmark OSM ids, one per line (w123 / r45 / 123)"},
    {"legible-px", "PX", "d_start: projected height on a 1080 px, 45 deg view (48)"},
    {"loa-legible-px", "PX",
     "an LOA hands over where its typical building or cell shrinks below this on that view (24)"},
    {"loa-ranges", "D1,D2,...",
     "distances (m) at which LOA 1, 2, ... take over (default: from the data; a shorter list "
     "goes on by x2.2)"},
    {"all-loas", nullptr,
     "store every LOA the cells make, also those that take over beyond 4 of the extent's "
     "longer sides, where no camera of the viewer goes (default: only those a camera sees)"},
    {"max-tile-triangles", "N", "quadtree split threshold (60000)"},
    {"quantization", "BITS", "mesh codec position bits, 8..24 (14)"},
    {"codec", "draco|meshopt",
     "mesh codec of terrain tiles, and of city tiles with --city-geometry mesh (draco)"},
    {"city-geometry", "prisms|mesh",
     "city tiles as 2.5D prisms extruded on load (prisms) or as meshes in the mesh codec"},
    {"half-widths", "W0,...,W8",
     "buffer half-widths (m) per road weight 0..5, rail, waterway, coastline "
     "(2,4,5,6,8,12,4,5,1)"},
    {"cell-window-vertices", "N",
     "cells of a road class with more linework vertices are computed in windows of about N "
     "(100000; 0: never)"},
    {"threads", "N", "worker threads (0: the hardware's; the pack is byte-identical for every N)"},
    {"labels", "on|off",
     "label candidates and their glyph atlas: street, landmark, place, water and POI names, "
     "shaped offline, and the POIs' icons (on)"},
    {"font", "FILE", "label font (DejaVu Sans Bold)"},
    {"fallback-font", "FILE", "label font for the characters the first lacks (GNU FreeSans)"},
    {"icon-font", "FILE", "POI icon font (Font Awesome 4, fonts-font-awesome)"},
    {"attribution", "TEXT",
     "a notice added to the pack's attribution, after the input's (\"; \" separates several)"},
    {"crs", "EPSG:CODE", "CityJSON: the CRS when the file names none (or another)"},
    {"lod", "L", "CityJSON: the LoD to read (1, 2, 2.2; default: the highest)"},
    {"osm", "FILE.osm.pbf", "CityJSON: roads, areas and places from OSM (the model has none)"},
    {"model-geometry", "none|landmarks|all",
     "CityJSON: the buildings that keep their own mesh (roofs, parts) instead of an extruded "
     "footprint (landmarks)"},
    {"report", "FILE.json", "write the summary as JSON"},
    {"quiet", nullptr, "no progress lines and no summary"},
    {"help", nullptr, "print the options and exit"},
    {"help-markdown", nullptr, "print the options as the Markdown page docs/cli.md and exit"},
};

constexpr const char *kSynopsis =
    " [INPUT.osm.pbf | INPUT.city.json] [--dem DEM] -o OUT.loapack [options]";

// "--name VALUE" of an option.
std::string spelled(const OptionSpec &o) {
    return std::string("--") + o.name + (o.value ? std::string(" ") + o.value : std::string());
}

std::string usage(const char *tool) {
    constexpr std::size_t kColumn = 31, kWidth = 96;
    std::string out = std::string("usage: ") + tool + kSynopsis + "\n";
    for (const OptionSpec &o : kOptions) {
        std::string line = "  " + spelled(o);
        // The help wraps at kWidth, continued under its own column.
        std::string words = o.help;
        if (line.size() + 1 > kColumn) {
            out += line + "\n";
            line.clear();
        }
        line.resize(kColumn, ' ');
        std::size_t at = 0;
        while (at < words.size()) {
            std::size_t end = words.find(' ', at);
            if (end == std::string::npos) end = words.size();
            const std::string word = words.substr(at, end - at);
            if (line.size() > kColumn && line.size() + 1 + word.size() > kWidth) {
                out += line + "\n";
                line.assign(kColumn, ' ');
            }
            if (line.size() > kColumn) line += ' ';
            line += word;
            at = end + 1;
        }
        out += line + "\n";
    }
    return out;
}

// A table cell's text: "|" escaped.
std::string escapeBars(std::string text) {
    for (std::size_t at = 0; (at = text.find('|', at)) != std::string::npos; at += 2)
        text.replace(at, 1, "\\|");
    return text;
}

std::string markdown(const char *tool) {
    std::string out = std::string("# ") + tool +
                      " command line\n\n"
                      "This page is generated from the option table of loamap-pack "
                      "(`tools/gen-cli-doc.sh`, which runs `loamap-pack --help-markdown`); a test "
                      "fails when it and the program disagree. `loamap-pack-mpi` takes the same "
                      "options.\n\n```\n" +
                      tool + kSynopsis + "\n```\n\n| option | what it does |\n|---|---|\n";
    for (const OptionSpec &o : kOptions) {
        out += "| `" + escapeBars(spelled(o)) + "` | " + escapeBars(o.help) + " |\n";
    }
    return out;
}

Result<std::vector<std::int64_t>> readIdList(const std::string &path) {
    std::ifstream in(path);
    if (!in) return fail(ErrorCode::Io, "cannot open landmark id list", path);
    std::vector<std::int64_t> ids;
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
        ++n;
        if (line.empty() || line[0] == '#') continue;
        std::int64_t sign = 1;
        std::size_t at = 0;
        if (line[0] == 'w') at = 1;
        if (line[0] == 'r') at = 1, sign = -1;
        char *end = nullptr;
        long long v = std::strtoll(line.c_str() + at, &end, 10);
        if (end == line.c_str() + at || v <= 0)
            return fail(ErrorCode::BadFormat, "line " + std::to_string(n) + ": not an OSM id",
                        path);
        ids.push_back(sign * v);
    }
    return ids;
}

} // namespace

Result<PackCommand> parsePackCommand(int argc, char **argv, const char *tool) {
    std::set<std::string> valued, flags;
    for (const OptionSpec &o : kOptions)
        (o.value ? valued : flags).insert(o.name);
    auto args = tools::Args::parse(argc, argv, valued, flags);
    if (!args) return tl::unexpected(args.error());
    if (args->has("help") || args->has("help-markdown")) {
        PackCommand help;
        help.help = true;
        help.usage = args->has("help-markdown") ? markdown(tool) : usage(tool);
        return help;
    }
    if (args->positionals().size() > 1 || (args->positionals().empty() && !args->has("dem")))
        return fail(ErrorCode::InvalidArgument,
                    "expected one OSM file and/or --dem\n" + usage(tool));
    const std::string input = args->positionals().empty() ? std::string() : args->positionals()[0];
    auto output = args->get("output");
    if (!output || output->empty())
        return fail(ErrorCode::InvalidArgument, "missing -o OUT.loapack");
    PackCommand cmd;
    cmd.input = input;
    cmd.output = *output;
    prep::Settings &s = cmd.settings;
    auto num = [&](const char *name, double &field, double lo, double hi) -> Result<void> {
        auto v = args->number(name, field);
        if (!v) return tl::unexpected(v.error());
        if (*v < lo || *v > hi)
            return fail(ErrorCode::InvalidArgument, std::string("--") + name + " out of range");
        field = *v;
        return {};
    };
    for (auto r :
         {num("k", s.landmarkK, 0.0, 100.0), num("opening-radius", s.openingRadiusM, 0.0, 100.0),
          num("built-up-threshold", s.builtUpThreshold, 0.0, 1.0),
          num("closing-radius", s.closingRadiusM, 0.0, 500.0),
          num("default-height", s.defaultHeightM, 1.0, 1000.0),
          num("legible-px", s.legiblePx, 1.0, 10000.0),
          num("loa-legible-px", s.loaLegiblePx, 1.0, 10000.0),
          num("cut-context", s.cutContextM, 0.0, 100000.0)})
        if (!r) return tl::unexpected(r.error());
    auto tris = args->integer("max-tile-triangles", int(s.maxTileTriangles));
    auto bits = args->integer("quantization", s.quantizationBits);
    if (!tris || *tris < 1000)
        return fail(ErrorCode::InvalidArgument, "--max-tile-triangles must be >= 1000");
    if (!bits || *bits < 8 || *bits > 24)
        return fail(ErrorCode::InvalidArgument, "--quantization must be 8..24");
    auto threads = args->integer("threads", 0);
    if (!threads || *threads < 0 || *threads > 256)
        return fail(ErrorCode::InvalidArgument, "--threads must be 0..256");
    s.threads = *threads;
    auto windowVertices = args->integer("cell-window-vertices", int(s.cellWindowVertices));
    if (!windowVertices || *windowVertices < 0 || (*windowVertices > 0 && *windowVertices < 100))
        return fail(ErrorCode::InvalidArgument, "--cell-window-vertices must be 0 or >= 100");
    s.cellWindowVertices = std::uint32_t(*windowVertices);
    s.maxTileTriangles = std::uint32_t(*tris);
    s.quantizationBits = *bits;
    if (auto c = args->get("codec")) {
        if (auto known = meshEncoder(*c); !known)
            return fail(ErrorCode::InvalidArgument, "--codec: " + known.error().message);
        s.codec = *c;
    }
    if (auto l = args->get("labels")) {
        if (*l != "on" && *l != "off")
            return fail(ErrorCode::InvalidArgument, "--labels must be on or off");
        s.labels = *l == "on";
    }
    if (auto c = args->get("crs")) s.crs = *c;
    if (auto l = args->get("lod")) s.lod = *l;
    if (auto o = args->get("osm")) s.osmLinework = *o;
    if (auto g = args->get("model-geometry")) {
        using G = prep::Settings::ModelGeometry;
        if (*g != "none" && *g != "landmarks" && *g != "all")
            return fail(ErrorCode::InvalidArgument,
                        "--model-geometry must be none, landmarks or all");
        s.modelGeometry = *g == "none" ? G::None : *g == "all" ? G::All : G::Landmarks;
    }
    if (auto f = args->get("font")) s.labelFont = *f;
    if (auto f = args->get("fallback-font")) s.labelFallbackFont = *f;
    if (auto f = args->get("icon-font")) s.iconFont = *f;
    if (auto a = args->get("attribution")) {
        for (std::size_t at = 0; at <= a->size();) {
            const std::size_t end = std::min(a->find("; ", at), a->size());
            if (end > at) s.attribution.push_back(a->substr(at, end - at));
            at = end + 2;
        }
        for (const std::string &n : s.attribution)
            if (n.size() > pack::kMaxAttributionText)
                return fail(ErrorCode::InvalidArgument,
                            "--attribution: a notice is longer than " +
                                std::to_string(pack::kMaxAttributionText) + " bytes");
    }
    if (auto g = args->get("city-geometry")) {
        if (*g != "prisms" && *g != "mesh")
            return fail(ErrorCode::InvalidArgument, "--city-geometry must be prisms or mesh");
        s.prisms = *g == "prisms";
    }
    if (args->has("bbox")) {
        auto b = args->numbers("bbox", 4);
        if (!b) return tl::unexpected(b.error());
        if (!((*b)[0] < (*b)[2] && (*b)[1] < (*b)[3]))
            return fail(ErrorCode::InvalidArgument,
                        "--bbox must be LON0,LAT0,LON1,LAT1 with LON0<LON1, LAT0<LAT1");
        s.bboxDeg = std::array<double, 4>{(*b)[0], (*b)[1], (*b)[2], (*b)[3]};
    }
    s.allLoas = args->has("all-loas");
    if (auto r = args->get("loa-ranges")) {
        double previous = 0.0;
        for (std::size_t at = 0; at <= r->size();) {
            const std::size_t comma = std::min(r->find(',', at), r->size());
            const std::string item = r->substr(at, comma - at);
            char *end = nullptr;
            const double d = std::strtod(item.c_str(), &end);
            if (item.empty() || *end != '\0' || !(d > previous) || d > 1e7)
                return fail(
                    ErrorCode::InvalidArgument,
                    "--loa-ranges must be increasing distances in metres (0 < D1 < D2 ...)");
            s.loaEdgesM.push_back(d);
            previous = d;
            at = comma + 1;
        }
    }
    if (args->has("half-widths")) {
        auto w = args->numbers("half-widths", s.halfWidthM.size());
        if (!w) return tl::unexpected(w.error());
        for (std::size_t i = 0; i < w->size(); ++i) {
            if ((*w)[i] < 0.0 || (*w)[i] > 100.0)
                return fail(ErrorCode::InvalidArgument, "--half-widths must be 0..100 m");
            s.halfWidthM[i] = (*w)[i];
        }
    }
    if (auto dem = args->get("dem")) s.demPath = *dem;
    {
        auto sp = args->number("terrain-spacing", s.terrainSpacingM);
        if (!sp) return tl::unexpected(sp.error());
        if (*sp < 1.0 || *sp > 10000.0)
            return fail(ErrorCode::InvalidArgument, "--terrain-spacing must be 1..10000 m");
        s.terrainSpacingM = *sp;
    }
    if (auto f = args->get("landmarks-file")) {
        auto ids = readIdList(*f);
        if (!ids) return tl::unexpected(ids.error());
        s.extraLandmarkIds = std::move(*ids);
    }
    cmd.quiet = args->has("quiet");
    if (auto path = args->get("report")) cmd.reportPath = *path;
    return cmd;
}

namespace {

// What the pack holds, LOA by LOA, and where the time went (not with --quiet).
void printSummary(const char *tool, const std::string &input, const std::string &output,
                  const prep::PackReport &r) {
    std::fprintf(stderr, "%s: %s -> %s\n", tool, input.c_str(), output.c_str());
    std::fprintf(stderr, "  buildings read %llu (footprints %zu), defaulted heights %llu\n",
                 (unsigned long long)r.read.buildingsRead, r.buildings,
                 (unsigned long long)r.read.buildingsDefaultedHeight);
    for (const auto &[why, n] : r.read.skipped)
        std::fprintf(stderr, "  skipped: %s: %llu\n", why.c_str(), (unsigned long long)n);
    for (const auto &[why, n] : r.read.repaired)
        std::fprintf(stderr, "  repaired: %s: %llu\n", why.c_str(), (unsigned long long)n);
    for (std::size_t k = 0; k < r.itemsPerLoa.size(); ++k) {
        if (k == 0) {
            std::fprintf(stderr, "  LOA0: %u buildings (typical %.0f m)\n", r.itemsPerLoa[0],
                         r.loaTypicalSizeM.empty() ? 0.0 : r.loaTypicalSizeM[0]);
            continue;
        }
        const std::uint32_t windows =
            k - 1 < r.cellWindowsPerLoa.size() ? r.cellWindowsPerLoa[k - 1] : 0;
        std::fprintf(
            stderr,
            "  LOA%zu: from %.0f m, %u blocks, %.1f buildings/block, volume error %.3f -> %.3f "
            "(sparse rule)%s\n",
            k, k < r.loaEdgesM.size() ? r.loaEdgesM[k] : 0.0, r.cellsPerLoa[k - 1],
            r.buildingsPerCell[k - 1], r.volumeErrorBefore[k - 1], r.volumeErrorAfter[k - 1],
            windows ? (", cells in " + std::to_string(windows) + " windows").c_str() : "");
    }
    for (const pack::LoaQuality &q : r.quality)
        std::fprintf(stderr,
                     "  LOA%u accuracy: %u blocks, Hausdorff to their buildings %.1f m mean, "
                     "%.1f m p95; volume error %.3f\n",
                     q.loa, q.blocks, q.hausdorffMeanM, q.hausdorffP95M, q.volumeError);
    for (std::size_t l = 0; l < r.landmarksPerLevel.size(); ++l)
        std::fprintf(stderr, "  landmarks at level >= %zu: %u\n", l, r.landmarksPerLevel[l]);
    for (std::size_t k = 0; k < r.perLoa.size(); ++k)
        std::fprintf(
            stderr, "  LOA%zu view: %llu items, %llu triangles, %.1f KiB (%.1f KiB stored here)\n",
            k, (unsigned long long)r.perLoa[k].items, (unsigned long long)r.perLoa[k].triangles,
            double(r.perLoa[k].bytes) / 1024.0, double(r.perLoa[k].storedBytes) / 1024.0);
    std::fprintf(stderr, "  %u tiles, %.2f MiB\n", r.tiles, double(r.bytes) / (1 << 20));
    if (r.atlasGlyphs)
        std::fprintf(stderr,
                     "  labels: %u streets, %u landmarks, %u places, %u waters; %u glyphs "
                     "(%u from the fallback font, %u in no font); %u names cut, %u cleaned\n",
                     r.labelsPerKind[0], r.labelsPerKind[1], r.labelsPerKind[2], r.labelsPerKind[3],
                     r.atlasGlyphs, r.fallbackGlyphs, r.missingGlyphs, r.labelsCut,
                     r.labelsCleaned);
    if (r.terrainTiles)
        std::fprintf(stderr, "  terrain: %u tiles, %zu void samples filled\n", r.terrainTiles,
                     r.terrainVoidsFilled);
    if (r.failedPolygons)
        std::fprintf(stderr, "  faces CGAL could not triangulate: %u (walls kept)\n",
                     r.failedPolygons);
    for (const auto &st : r.stages) {
        std::fprintf(stderr, "  %-34s %7.2f s", st.name.c_str(), st.seconds);
        if (st.peakMiB > 0.0) std::fprintf(stderr, ", peak RSS %.0f MiB", st.peakMiB);
        std::fputc('\n', stderr);
    }
}

} // namespace

Result<int> runPack(const PackCommand &cmd, const prep::Split &split, const char *tool) {
    const prep::Settings &s = cmd.settings;
    const std::string &input = cmd.input;
    const std::string *output = &cmd.output;
    // One voice: rank 0 prints progress and the summary; every rank holds the same report.
    const bool quiet = cmd.quiet || split.rank() != 0;
    const auto start = std::chrono::steady_clock::now();
    // Stage lines with elapsed time; on a terminal, long stages also draw a bar in place.
    const bool tty = isatty(fileno(stderr)) != 0;
    auto progress = [&](const std::string &stage, double fraction) {
        if (quiet) return;
        const double t =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (fraction <= 0.0) {
            std::fprintf(stderr, "%s[%6.2f s] %s ...\n", tty ? "\r\033[K" : "", t, stage.c_str());
        } else if (tty) {
            const int filled = static_cast<int>(fraction * 30.0 + 0.5);
            std::fprintf(stderr, "\r  [%-30s] %3.0f %%",
                         std::string(std::size_t(filled), '#').c_str(), fraction * 100.0);
            if (fraction >= 1.0) std::fputc('\n', stderr);
        }
    };
    auto report = prep::buildPack(input, *output, s, progress, split);
    if (!report) return tl::unexpected(report.error());
    prep::PackReport &r = *report;
    if (split.rank() != 0) return 0;
    if (!cmd.reportPath.empty()) { // the positional accuracy, from the pack as written
        auto written = pack::PackReader::open(*output);
        if (!written) return tl::unexpected(written.error());
        auto quality = pack::measureQuality(*written);
        if (!quality) return tl::unexpected(quality.error());
        r.quality = std::move(*quality);
    }
    if (!cmd.quiet) printSummary(tool, input.empty() ? s.demPath : input, *output, r);
    for (const auto &w : r.warnings) // warnings even when quiet
        std::fprintf(stderr, "%s: warning: %s\n", tool, w.c_str());
    if (!cmd.reportPath.empty()) {
        const std::string json = r.toJson();
        auto w = writeFileAtomically(
            cmd.reportPath, {reinterpret_cast<const std::uint8_t *>(json.data()), json.size()});
        if (!w) return tl::unexpected(w.error());
    }
    return 0;
}

} // namespace loamap::prep
