#pragma once
// A tiny work-sharing loop over std::thread (core links QtCore only, so no QtConcurrent).

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <stop_token>
#include <thread>
#include <vector>

namespace torsion::core::detail {

/// Calls body(i) for i in [0, count) on up to `threads` threads (0 = hardware concurrency).
/// Items are handed out one at a time (runs differ in cost). Stops handing out items once
/// `stop` is requested. The first exception thrown by a body is rethrown after all threads joined.
inline void parallelFor(std::size_t count, int threads,
                        const std::function<void(std::size_t)> &body,
                        const std::stop_token &stop = {})
{
    if (count == 0)
        return;
    std::size_t n = threads > 0 ? std::size_t(threads)
                                : std::max<std::size_t>(1, std::thread::hardware_concurrency());
    n = std::min(n, count);
    std::atomic<std::size_t> next{0};
    std::exception_ptr failure;
    std::mutex failureMutex;
    auto worker = [&] {
        for (;;) {
            if (stop.stop_requested())
                return;
            const std::size_t i = next.fetch_add(1);
            if (i >= count)
                return;
            try {
                body(i);
            } catch (...) {
                const std::lock_guard lock(failureMutex);
                if (!failure)
                    failure = std::current_exception();
                next.store(count); // stop handing out work
                return;
            }
        }
    };
    std::vector<std::thread> pool;
    pool.reserve(n - 1);
    for (std::size_t t = 1; t < n; ++t)
        pool.emplace_back(worker);
    worker();
    for (std::thread &t : pool)
        t.join();
    if (failure)
        std::rethrow_exception(failure);
}

} // namespace torsion::core::detail
