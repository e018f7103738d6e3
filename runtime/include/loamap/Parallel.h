// SPDX-License-Identifier: MIT
// One way to run independent work items on several threads, used by the preprocessor's
// stages and the runtime's step tessellation: a fixed number of threads take indices in order
// from a shared counter; the first exception is carried back to the caller.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace loamap {

/** The thread count to use when a caller asks for `requested` (<= 0: the hardware's; 1 in a
 *  browser page, which has no threads without cross-origin isolation). */
inline int resolveThreads(int requested) {
#if defined(__EMSCRIPTEN__) && !defined(__EMSCRIPTEN_PTHREADS__)
    (void)requested;
    return 1;
#endif
    if (requested > 0) return requested;
    return int(std::max(1u, std::thread::hardware_concurrency()));
}

/**
 * Calls `fn(i)` once for every i in [0, n), on min(threads, n) threads (the calling thread is
 * one of them; threads <= 1 runs everything inline, in order). `fn` must be safe to call
 * concurrently for different i; results belong in per-index slots so the output does not
 * depend on the thread count. If any call throws, the remaining indices are skipped and the
 * first exception is rethrown here after every thread has stopped.
 */
template <typename Fn> void parallelFor(std::size_t n, int threads, Fn &&fn) {
#if defined(__EMSCRIPTEN__) && !defined(__EMSCRIPTEN_PTHREADS__)
    threads = 1; // no threads in a browser page
#endif
    const std::size_t workers = std::min<std::size_t>(std::size_t(std::max(threads, 1)), n);
    if (workers <= 1) {
        for (std::size_t i = 0; i < n; ++i)
            fn(i);
        return;
    }
    std::atomic<std::size_t> next{0};
    std::atomic<bool> stop{false};
    std::exception_ptr error;
    std::mutex errorMutex;
    auto loop = [&] {
        for (std::size_t i = next++; i < n && !stop; i = next++) {
            try {
                fn(i);
            } catch (...) {
                std::lock_guard<std::mutex> lock(errorMutex);
                if (!error) error = std::current_exception();
                stop = true;
            }
        }
    };
    std::vector<std::thread> pool;
    pool.reserve(workers - 1);
    for (std::size_t t = 1; t < workers; ++t)
        pool.emplace_back(loop);
    loop();
    for (std::thread &t : pool)
        t.join();
    if (error) std::rethrow_exception(error);
}

} // namespace loamap
