// SPDX-License-Identifier: MIT
// A folder of region packs: which are shown follows the camera, an update replaces a pack
// between frames, the folder stays within its disk budget.
#include <loamap/FileIo.h>
#include <loamap/Geodesy.h>
#include <loamap/PackStore.h>
#include <loamap/pack/ByteSource.h>
#include <loamap/pack/PackReader.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <optional>
#include <sys/stat.h>

namespace fs = std::filesystem;

namespace loamap {

namespace {

constexpr const char *kSuffix = ".loapack";

// What tells a file from the one that was there before: an install renames a new file over.
struct FileId {
    std::uint64_t device = 0, inode = 0, size = 0;
    std::int64_t modifiedNs = 0;
    bool operator==(const FileId &) const = default;
};

std::optional<FileId> fileId(const std::string &path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return std::nullopt;
    return FileId{std::uint64_t(st.st_dev), std::uint64_t(st.st_ino), std::uint64_t(st.st_size),
                  std::int64_t(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec};
}

bool validRegion(const std::string &r) {
    return !r.empty() && r.size() <= 128 && r.front() != '.' &&
           std::all_of(r.begin(), r.end(), [](char c) {
               return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ||
                      c == '.';
           });
}

Result<std::shared_ptr<const pack::PackReader>> openPread(const std::string &path) {
    auto source = pack::fileSource(path);
    if (!source) return tl::unexpected(source.error());
    auto r = pack::PackReader::openSource(std::move(*source), 5.0);
    if (!r) return tl::unexpected(r.error());
    return std::make_shared<const pack::PackReader>(std::move(*r));
}

} // namespace

struct PackStore::Impl {
    std::string folder;
    PackStoreOptions options;
    struct Region {
        FileId id;                                    // of the file whose extent is below
        std::array<glm::dvec3, 4> cornersDeg{};       // the extent's corners: lat, lon, height
        std::shared_ptr<const pack::PackReader> pack; // while shown (or just opened)
        std::uint32_t layer = 0;                      // the map's id for it; 0: not shown
        FileId shownId;                               // the file the map shows
        std::uint64_t lastShown = 0;                  // sync count
        bool known = false;                           // id and corners set
    };
    std::map<std::string, Region> regions;
    std::uint64_t syncs = 0;
    std::vector<std::string> problems;

    std::string pathOf(const std::string &region) const { return folder + "/" + region + kSuffix; }

    std::map<std::string, std::uint64_t> files() const {
        std::map<std::string, std::uint64_t> out;
        std::error_code ec;
        for (const auto &e : fs::directory_iterator(folder, ec)) {
            const std::string name = e.path().filename().string();
            if (name.size() <= std::strlen(kSuffix) || !e.is_regular_file(ec) ||
                name.compare(name.size() - std::strlen(kSuffix), std::string::npos, kSuffix) != 0)
                continue;
            const std::string region = name.substr(0, name.size() - std::strlen(kSuffix));
            if (validRegion(region)) out[region] = std::uint64_t(e.file_size(ec));
        }
        return out;
    }
};

PackStore::PackStore(std::unique_ptr<Impl> impl) : mImpl(std::move(impl)) {}
PackStore::~PackStore() = default;

Result<std::unique_ptr<PackStore>> PackStore::open(const std::string &folder,
                                                   const PackStoreOptions &options) {
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (!fs::is_directory(folder, ec))
        return fail(ErrorCode::Io, "not a folder the store can use", folder);
    if (!(options.reachM >= 0.0)) return fail(ErrorCode::InvalidArgument, "reach must be >= 0");
    auto impl = std::make_unique<Impl>();
    impl->folder = folder;
    impl->options = options;
    return std::unique_ptr<PackStore>(new PackStore(std::move(impl)));
}

std::vector<std::string> PackStore::regions() const {
    std::vector<std::string> out;
    for (const auto &[r, bytes] : mImpl->files())
        out.push_back(r);
    return out;
}

std::uint64_t PackStore::diskBytes() const {
    std::uint64_t sum = 0;
    for (const auto &[r, bytes] : mImpl->files())
        sum += bytes;
    return sum;
}

Result<void> PackStore::install(const std::string &region, std::span<const std::uint8_t> bytes) {
    Impl &d = *mImpl;
    if (!validRegion(region))
        return fail(ErrorCode::InvalidArgument,
                    "region '" + region + "': letters, digits, '-', '_' and '.' only, up to 128",
                    d.folder);
    if (auto check = pack::PackReader::fromBytes({bytes.begin(), bytes.end()}, region); !check)
        return fail(check.error().code, "region " + region + ": " + check.error().message,
                    d.folder);
    auto files = d.files();
    std::uint64_t total = 0;
    for (const auto &[r, n] : files)
        total += r == region ? 0 : n; // the old one of the region goes
    // The least recently shown first, never one shown now.
    std::vector<std::pair<std::uint64_t, std::string>> order;
    for (const auto &[r, n] : files) {
        if (r == region) continue;
        const auto it = d.regions.find(r);
        if (it != d.regions.end() && it->second.layer != 0) continue;
        order.emplace_back(it == d.regions.end() ? 0 : it->second.lastShown, r);
    }
    std::sort(order.begin(), order.end());
    std::vector<std::string> evict;
    for (const auto &[when, r] : order) {
        if (total + bytes.size() <= d.options.diskBudgetBytes) break;
        total -= files[r];
        evict.push_back(r);
    }
    if (total + bytes.size() > d.options.diskBudgetBytes)
        return fail(ErrorCode::Unsupported,
                    "region " + region + " (" + std::to_string(bytes.size()) +
                        " bytes) does not fit the disk budget of " +
                        std::to_string(d.options.diskBudgetBytes) + " bytes beside the packs shown",
                    d.folder);
    for (const std::string &r : evict) {
        std::error_code ec;
        fs::remove(d.pathOf(r), ec);
        d.regions.erase(r);
    }
    return writeFileAtomically(d.pathOf(region), bytes);
}

Result<bool> PackStore::sync(MapRenderer &map) {
    Impl &d = *mImpl;
    ++d.syncs;
    d.problems.clear();
    const auto base = map.packs().front();
    const pack::Origin &o = base->manifest().origin;
    const glm::dvec2 lookAt(map.camera().targetEnu);
    std::error_code ec;
    const fs::path basePath = fs::weakly_canonical(base->path(), ec);
    bool changed = false;
    const auto files = d.files();
    for (auto &[name, r] : d.regions) // gone from the folder: no longer shown
        if (!files.count(name) && r.layer != 0) {
            map.removePack(r.layer);
            r.layer = 0, r.pack.reset(), changed = true;
        }
    for (auto it = d.regions.begin(); it != d.regions.end();)
        it = files.count(it->first) ? std::next(it) : d.regions.erase(it);
    for (const auto &[name, bytes] : files) {
        const std::string path = d.pathOf(name);
        if (fs::weakly_canonical(path, ec) == basePath) continue; // the map's own
        const auto id = fileId(path);
        if (!id) continue;
        Impl::Region &r = d.regions[name];
        if (!r.known || !(r.id == *id)) { // new or replaced: its extent from its manifest
            auto opened = openPread(path);
            if (!opened) {
                d.problems.push_back(name + ": " + opened.error().message);
                continue; // shown as it was (if it was) until it opens again
            }
            r.pack = std::move(*opened), r.id = *id, r.known = true;
            const pack::Origin &p = r.pack->manifest().origin;
            const auto &b = p.boundsM;
            const glm::dvec2 c[4] = {{b[0], b[1]}, {b[2], b[1]}, {b[2], b[3]}, {b[0], b[3]}};
            for (int k = 0; k < 4; ++k)
                r.cornersDeg[std::size_t(k)] =
                    enuToGeodetic(p.latDeg, p.lonDeg, p.heightM, glm::dvec3(c[k], 0.0));
        }
        // Distance from the look-at to the extent, in the map's frame.
        std::array<double, 4> box{1e300, 1e300, -1e300, -1e300};
        for (const glm::dvec3 &g : r.cornersDeg) {
            const glm::dvec3 q = geodeticToEnu(o.latDeg, o.lonDeg, o.heightM, g.x, g.y, g.z);
            box = {std::min(box[0], q.x), std::min(box[1], q.y), std::max(box[2], q.x),
                   std::max(box[3], q.y)};
        }
        const double dx = std::max({box[0] - lookAt.x, lookAt.x - box[2], 0.0});
        const double dy = std::max({box[1] - lookAt.y, lookAt.y - box[3], 0.0});
        const bool wanted = std::hypot(dx, dy) <= d.options.reachM;
        if (wanted && !r.pack) { // known, not shown: open it again
            auto opened = openPread(path);
            if (!opened) {
                d.problems.push_back(name + ": " + opened.error().message);
                continue;
            }
            r.pack = std::move(*opened);
        }
        if (wanted && r.layer == 0) {
            auto added = map.addPack(r.pack);
            if (!added) return tl::unexpected(added.error());
            r.layer = *added, r.shownId = r.id, changed = true;
        } else if (wanted && !(r.shownId == r.id)) {
            if (auto ok = map.replacePack(r.layer, r.pack); !ok) return tl::unexpected(ok.error());
            r.shownId = r.id, changed = true;
        } else if (!wanted && r.layer != 0) {
            map.removePack(r.layer);
            r.layer = 0, changed = true;
        }
        if (wanted) r.lastShown = d.syncs;
        if (r.layer == 0) r.pack.reset(); // only its extent is kept
    }
    return changed;
}

std::vector<std::string> PackStore::shown() const {
    std::vector<std::string> out;
    for (const auto &[name, r] : mImpl->regions)
        if (r.layer != 0) out.push_back(name);
    return out;
}

const std::vector<std::string> &PackStore::problems() const noexcept { return mImpl->problems; }

} // namespace loamap
