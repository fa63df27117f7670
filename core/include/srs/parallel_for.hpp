#pragma once
// A minimal deterministic parallel-for: task i always writes its own output
// slot, so results never depend on which thread ran which task; the calling
// thread works too. Exceptions are rethrown after all tasks ran: the one of
// the lowest task index, so the error reported does not depend on timing.
// The helper threads are a persistent pool (core/src/worker_pool.cpp), shared
// by every caller; nested and concurrent calls are fine, since each caller
// runs its own tasks and waits only for helpers that already started them.
#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace srs::detail {

/// Runs `work` on the calling thread and, at the same time, on up to
/// `helpers` threads of the pool; returns once every run has returned.
/// `work` must take tasks until none is left, and must not throw.
void runWithHelpers(int helpers, const std::function<void()>& work);

/// Runs task(i) for i in [0, taskCount) on `workers` threads (≤ 1: in the caller).
template <class Index, class Task>
void parallelFor(Index taskCount, int workers, const Task& task) {
    const auto n = static_cast<std::size_t>(taskCount);
    const int threads =
        static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(std::max(workers, 1)), n));
    if (threads <= 1) {  // every task runs here too, then the first error
        std::exception_ptr first;
        for (std::size_t i = 0; i < n; ++i) {
            try {
                task(static_cast<Index>(i));
            } catch (...) {
                if (!first)
                    first = std::current_exception();
            }
        }
        if (first)
            std::rethrow_exception(first);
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
    runWithHelpers(threads - 1, work);
    for (auto& e : errors)
        if (e)
            std::rethrow_exception(e);
}

/// parallelFor over tasks that depend on earlier ones: task i starts only
/// after every task in after[i] (each index < i) has finished. Tasks are
/// claimed in index order, so a dependency is always claimed, and running,
/// before its dependants: no deadlock. Deterministic as parallelFor is.
template <class Task>
void parallelForAfter(const std::vector<std::vector<std::size_t>>& after, int workers,
                      const Task& task) {
    const std::size_t n = after.size();
    for (std::size_t i = 0; i < n; ++i)
        for (const std::size_t d : after[i])
            if (d >= i)
                throw std::logic_error("parallelForAfter: task " + std::to_string(i) +
                                       " depends on a later task " + std::to_string(d));
    std::vector<char> done(n, 0);
    std::mutex mutex;
    std::condition_variable finished;
    parallelFor(n, workers, [&](std::size_t i) {
        if (workers > 1) {
            std::unique_lock lock(mutex);
            finished.wait(lock, [&] {
                return std::all_of(after[i].begin(), after[i].end(),
                                   [&](std::size_t d) { return done[d] != 0; });
            });
        }
        // marked done even when it throws: its dependants still run (and
        // their errors, if any, come after its own in index order)
        struct MarkDone {
            std::mutex& mutex;
            std::condition_variable& finished;
            char& flag;
            ~MarkDone() {
                {
                    const std::lock_guard lock(mutex);
                    flag = 1;
                }
                finished.notify_all();
            }
        } mark{mutex, finished, done[i]};
        task(i);
    });
}

}  // namespace srs::detail
