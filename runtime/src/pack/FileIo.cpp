// SPDX-License-Identifier: MIT
#include <loamap/FileIo.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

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

Result<std::string> readTextFile(const std::string &path, const char *what, std::size_t maxBytes) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return fail(ErrorCode::Io, std::string("cannot open ") + what, path);
    std::string text;
    char buf[1 << 16];
    while (in.read(buf, sizeof buf) || in.gcount() > 0) {
        text.append(buf, std::size_t(in.gcount()));
        if (text.size() > maxBytes)
            return fail(ErrorCode::InvalidArgument,
                        std::string(what) + " is larger than " + std::to_string(maxBytes >> 20) +
                            " MB",
                        path);
    }
    return text;
}

} // namespace loamap
