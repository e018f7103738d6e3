// SPDX-License-Identifier: MIT
#include <loamap/Result.h>

namespace loamap {

const char *errorCodeName(ErrorCode code) noexcept {
    switch (code) {
    case ErrorCode::Io:
        return "io";
    case ErrorCode::InvalidArgument:
        return "invalid_argument";
    case ErrorCode::BadFormat:
        return "bad_format";
    case ErrorCode::Truncated:
        return "truncated";
    case ErrorCode::Version:
        return "version";
    case ErrorCode::Checksum:
        return "checksum";
    case ErrorCode::Environment:
        return "environment";
    case ErrorCode::Shader:
        return "shader";
    case ErrorCode::Unsupported:
        return "unsupported";
    case ErrorCode::Internal:
        return "internal";
    }
    return "unknown";
}

std::string Error::describe() const { return path.empty() ? message : path + ": " + message; }

} // namespace loamap
