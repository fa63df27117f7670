#pragma once
// A minimal deterministic parallel-for: task i always writes its own output
// slot, so results never depend on which thread ran which task; the calling
// thread works too. Exceptions are rethrown after all tasks ran: the one of
// the lowest task index, so the error reported does not depend on timing.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace srs::detail {

/// Runs task(i) for i in [0, taskCount) on `workers` threads (≤ 1: in the caller).
template <class Index, class Task>
void parallelFor(Index taskCount, int workers, const Task& task) {
    const auto n = static_cast<std::size_t>(taskCount);
    const int threads =
        static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(std::max(workers, 1)), n));
    if (threads <= 1) {
        for (std::size_t i = 0; i < n; ++i)
            task(static_cast<Index>(i));
        return;
    }
    std::atomic<std::size_t> next{0};
    std::vector<std::exception_ptr> errors(n);
    const auto work = [&] {
        for (std::size_t i = next.fetch_add(1, std::memory_order_relaxed); i < n;
             i = next.fetch_add(1, std::memory_order_relaxed)) {
            try {
                task(static_cast<Index>(i));
            } catch (...) {
                errors[i] = std::current_exception();
            }
        }
    };
    {
        std::vector<std::jthread> pool;
        pool.reserve(static_cast<std::size_t>(threads - 1));
        for (int t = 1; t < threads; ++t)
            pool.emplace_back(work);
        work();
    }
    for (auto& e : errors)
        if (e)
            std::rethrow_exception(e);
}

}  // namespace srs::detail
