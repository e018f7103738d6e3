// SPDX-License-Identifier: MIT
#include <loamap/FileIo.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace loamap {

Result<void> writeFileAtomically(const std::string &path, std::span<const std::uint8_t> bytes) {
    const std::string tmp = path + ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) return fail(ErrorCode::Io, "cannot create temp file " + tmp, path);
        out.write(reinterpret_cast<const char *>(bytes.data()),
                  static_cast<std::streamsize>(bytes.size()));
        out.flush();
        if (!out) {
            out.close();
            std::remove(tmp.c_str());
            return fail(ErrorCode::Io, "write failed (disk full?)", path);
        }
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        std::remove(tmp.c_str());
        return fail(ErrorCode::Io, "cannot rename " + tmp + ": " + ec.message(), path);
    }
    return {};
}

} // namespace loamap
