// SPDX-License-Identifier: MIT
// K x K copies of an OSM extract side by side, for benchmarks that need a larger city than the
// bundled ones (tools/bench-mpi-lines.sh): each copy shifted by the extract's box, its ids moved
// by a multiple of 2^34 so no two copies share one. Nodes first, then ways, then relations.
//
//   loamap-tile-osm IN.osm.pbf K OUT.osm.pbf
#include <osmium/builder/attr.hpp>
#include <osmium/io/any_input.hpp>
#include <osmium/io/any_output.hpp>
#include <osmium/memory/buffer.hpp>
#include <osmium/osm.hpp>

#include <cstdio>
#include <cstdlib>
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

int main(int argc, char **argv) {
    if (argc != 4) {
        std::fprintf(stderr, "usage: loamap-tile-osm IN.osm.pbf K OUT.osm.pbf\n");
        return 2;
    }
    const int k = std::atoi(argv[2]);
    if (k < 1 || k > 16) {
        std::fprintf(stderr, "loamap-tile-osm: K must be 1..16, not %s\n", argv[2]);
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
        const double w = box.top_right().lon() - box.bottom_left().lon();
        const double h = box.top_right().lat() - box.bottom_left().lat();
        osmium::Box all = box;
        all.extend(osmium::Location(box.top_right().lon() + (k - 1) * w,
                                    box.top_right().lat() + (k - 1) * h));
        header.boxes().clear();
        header.add_box(all);
        osmium::io::Writer writer{argv[3], header, osmium::io::overwrite::allow};
        for (const auto type :
             {osmium::item_type::node, osmium::item_type::way, osmium::item_type::relation})
            for (int c = 0; c < k * k; ++c) {
                osmium::memory::Buffer out{1 << 20, osmium::memory::Buffer::auto_grow::yes};
                for (const osmium::memory::Buffer &b : in)
                    for (const osmium::OSMObject &o : b.select<osmium::OSMObject>()) {
                        if (o.type() != type) continue;
                        const std::size_t at = out.committed();
                        out.add_item(o);
                        out.commit();
                        shifted(out.get<osmium::OSMObject>(at), c, (c % k) * w, (c / k) * h);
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
