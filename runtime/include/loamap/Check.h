// SPDX-License-Identifier: MIT
// Broken contracts: our own bugs, never bad input (bad input is a Result, Result.h).
//   LOAMAP_CHECK(condition, message)   always on: prints "file:line: check failed: condition:
//                                      message" to stderr and aborts.
//   LOAMAP_ASSERT(condition, message)  the same in debug builds; compiled out under NDEBUG
//                                      (the condition is not evaluated).
// `message` is a C string. Neither throws, so both are fit for the frame path.
#pragma once

namespace loamap::detail {

/** Prints where and what failed, then aborts. */
[[noreturn]] void checkFailed(const char *condition, const char *message, const char *file,
                              int line) noexcept;

} // namespace loamap::detail

#define LOAMAP_CHECK(condition, message)                                                           \
    do {                                                                                           \
        if (!(condition))                                                                          \
            ::loamap::detail::checkFailed(#condition, (message), __FILE__, __LINE__);              \
    } while (false)

#ifdef NDEBUG
#define LOAMAP_ASSERT(condition, message)                                                          \
    do {                                                                                           \
        (void)sizeof(condition);                                                                   \
    } while (false)
#else
#define LOAMAP_ASSERT(condition, message) LOAMAP_CHECK(condition, message)
#endif
