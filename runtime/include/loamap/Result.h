// SPDX-License-Identifier: MIT
#pragma once

#include <tl/expected.hpp>

#include <string>
#include <utility>

namespace loamap {

/** What went wrong, coarsely, so callers (and the C API) can branch on it. */
enum class ErrorCode {
    Io,              ///< a file could not be opened, read, written or renamed
    InvalidArgument, ///< a caller or command-line argument is out of range or malformed
    BadFormat,       ///< bytes do not follow the expected format (magic, layout, counts)
    Truncated,       ///< data ends before a field or section it declares
    Version,         ///< a format version this build does not read
    Checksum,        ///< stored and computed checksums differ
    Environment,     ///< EGL/GL not available, extension missing, context lost
    Shader,          ///< shader compile or link failure (message carries the log)
    Unsupported,     ///< valid input using a feature this build does not handle
    Internal,        ///< a broken invariant caught at a stage boundary
};

/** Stable lower-case name of a code, for messages and JSON. */
const char *errorCodeName(ErrorCode code) noexcept;

/**
 * An error for bad input or a failing environment (STYLE.md section 4): a code, a message
 * that names the problem, and the file it concerns (empty when none).
 */
struct Error {
    ErrorCode code = ErrorCode::Internal;
    std::string message;
    std::string path;

    /** "path: message" (or just the message), as printed by the tools. */
    std::string describe() const;
};

/** A value or an Error (tl::expected from Debian's libexpected-dev). */
template <typename T> using Result = tl::expected<T, Error>;

/** Shorthand for returning an error: `return fail(ErrorCode::Io, "cannot open", path);`. */
inline tl::unexpected<Error> fail(ErrorCode code, std::string message, std::string path = {}) {
    return tl::unexpected<Error>(Error{code, std::move(message), std::move(path)});
}

} // namespace loamap
