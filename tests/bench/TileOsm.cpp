// SPDX-License-Identifier: MIT
// K x K copies of an OSM extract side by side, for benchmarks that need a larger city than the
// bundled ones (tools/bench-mpi-lines.sh): each copy shifted by the extract's box, its ids moved
// by a multiple of 2^34 so no two copies share one. Nodes first, then ways, then relations.
// With --sparse, N copies 50 to 200 km apart along a line (the spacing of loamap-bench
// --sparse-copies): a sparse extent as a file, so that tilemaker and loamap-pack read the same
// input (tools/bench-packs.sh).
//
//   loamap-tile-osm IN.osm.pbf K OUT.osm.pbf
//   loamap-tile-osm IN.osm.pbf --sparse N OUT.osm.pbf
#include <osmium/builder/attr.hpp>
#include <osmium/io/any_input.hpp>
#include <osmium/io/any_output.hpp>
#include <osmium/memory/buffer.hpp>
#include <osmium/osm.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

namespace {

constexpr osmium::object_id_type kIdStride = osmium::object_id_type(1) << 34;

void shifted(osmium::OSMObject &o, int copy, double dLon, double dLat) {
    const osmium::object_id_type by = kIdStride * copy;
    o.set_id(o.id() + (o.id() < 0 ? -by : by));
    if (o.type() == osmium::item_type::node) {
        auto &n = static_cast<osmium::Node &>(o);
        const osmium::Location l = n.location();
        if (l.valid()) n.set_location(osmium::Location(l.lon() + dLon, l.lat() + dLat));
    } else if (o.type() == osmium::item_type::way) {
        for (osmium::NodeRef &r : static_cast<osmium::Way &>(o).nodes())
            r.set_ref(r.ref() + (r.ref() < 0 ? -by : by)), r.set_location(osmium::Location{});
    } else if (o.type() == osmium::item_type::relation) {
        for (osmium::RelationMember &m : static_cast<osmium::Relation &>(o).members())
            m.set_ref(m.ref() + (m.ref() < 0 ? -by : by));
    }
}

} // namespace

// Copy `c`'s shift in metres: side by side in a K x K grid of the box (w x h metres), or
// along a line 50, 100, 150 or 200 km after the copy before (the sparse layout).
struct Layout {
    bool sparse = false;
    int k = 1;
    double w = 0.0, h = 0.0;
    int copies() const { return sparse ? k : k * k; }
    std::pair<double, double> offsetM(int c) const {
        if (!sparse) return {(c % k) * w, (c / k) * h};
        double x = 0.0;
        for (int i = 0; i < c; ++i)
            x += 50000.0 + 150000.0 * double((i * 7) % 4) / 3.0;
        return {x, 0.3 * x};
    }
};

int main(int argc, char **argv) {
    const bool sparse = argc == 5 && std::strcmp(argv[2], "--sparse") == 0;
    if (argc != 4 && !sparse) {
        std::fprintf(stderr, "usage: loamap-tile-osm IN.osm.pbf K OUT.osm.pbf\n"
                             "       loamap-tile-osm IN.osm.pbf --sparse N OUT.osm.pbf\n");
        return 2;
    }
    const char *outPath = argv[sparse ? 4 : 3];
    const int k = std::atoi(argv[sparse ? 3 : 2]);
    if (k < 1 || k > (sparse ? 64 : 16)) {
        std::fprintf(stderr, "loamap-tile-osm: %s must be 1..%d, not %s\n", sparse ? "N" : "K",
                     sparse ? 64 : 16, argv[sparse ? 3 : 2]);
        return 2;
    }
    try {
        osmium::io::Reader reader{argv[1]};
        osmium::io::Header header = reader.header();
        std::vector<osmium::memory::Buffer> in;
        osmium::Box box;
        while (osmium::memory::Buffer b = reader.read()) {
            for (const osmium::Node &n : b.select<osmium::Node>())
                if (n.location().valid()) box.extend(n.location());
            in.push_back(std::move(b));
        }
        reader.close();
        if (!box.valid())
            throw std::runtime_error(std::string(argv[1]) + ": no node has a location");
        // Degrees per metre at the box's middle latitude.
        const double midLat = 0.5 * (box.top_right().lat() + box.bottom_left().lat());
        const double lonPerM = 1.0 / (111320.0 * std::cos(midLat * M_PI / 180.0)),
                     latPerM = 1.0 / 111132.0;
        Layout layout{sparse, k, (box.top_right().lon() - box.bottom_left().lon()) / lonPerM,
                      (box.top_right().lat() - box.bottom_left().lat()) / latPerM};
        osmium::Box all = box;
        for (int c = 0; c < layout.copies(); ++c) {
            const auto [dx, dy] = layout.offsetM(c);
            all.extend(osmium::Location(box.top_right().lon() + dx * lonPerM,
                                        box.top_right().lat() + dy * latPerM));
        }
        if (all.top_right().lat() > 85.0 || all.top_right().lon() > 180.0)
            throw std::runtime_error(std::string(argv[1]) + ": the copies would reach beyond " +
                                     "180 degrees east or 85 north");
        header.boxes().clear();
        header.add_box(all);
        osmium::io::Writer writer{outPath, header, osmium::io::overwrite::allow};
        for (const auto type :
             {osmium::item_type::node, osmium::item_type::way, osmium::item_type::relation})
            for (int c = 0; c < layout.copies(); ++c) {
                const auto [dx, dy] = layout.offsetM(c);
                osmium::memory::Buffer out{1 << 20, osmium::memory::Buffer::auto_grow::yes};
                for (const osmium::memory::Buffer &b : in)
                    for (const osmium::OSMObject &o : b.select<osmium::OSMObject>()) {
                        if (o.type() != type) continue;
                        const std::size_t at = out.committed();
                        out.add_item(o);
                        out.commit();
                        shifted(out.get<osmium::OSMObject>(at), c, dx * lonPerM, dy * latPerM);
                    }
                writer(std::move(out));
            }
        writer.close();
    } catch (const std::exception &e) {
        std::fprintf(stderr, "loamap-tile-osm: %s\n", e.what());
        return 1;
    }
    return 0;
}
