// detail::parallelFor and parallelForAfter: every task runs once, a task
// starts only after its dependencies finished, errors come back in task order.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include "srs/parallel_for.hpp"

namespace {

using srs::detail::parallelFor;
using srs::detail::parallelForAfter;

TEST(ParallelFor, EveryTaskRunsExactlyOnce) {
    for (const int workers : {1, 2, 5}) {
        std::vector<std::atomic<int>> runs(100);
        parallelFor(100, workers, [&](int i) { ++runs[static_cast<std::size_t>(i)]; });
        for (const auto& r : runs)
            EXPECT_EQ(r.load(), 1) << workers << " workers";
    }
}

TEST(ParallelFor, RethrowsTheErrorOfTheLowestTask) {
    const auto run = [](int workers) {
        parallelFor(10, workers, [](int i) {
            if (i == 7)
                throw std::runtime_error("seven");
            if (i == 3)
                throw std::runtime_error("three");
        });
    };
    for (const int workers : {1, 2, 4}) {
        try {
            run(workers);
            FAIL() << "no error";
        } catch (const std::runtime_error& e) {
            EXPECT_STREQ(e.what(), "three");
        }
    }
}

// A diamond and a chain; the early tasks sleep so that, without the waiting,
// a second worker would start a dependant before its dependency finished.
TEST(ParallelForAfter, ATaskStartsOnlyAfterItsDependenciesFinished) {
    const std::vector<std::vector<std::size_t>> after{{}, {}, {0}, {0, 1}, {2, 3}, {}, {4, 5}};
    for (const int workers : {1, 2, 3, 8}) {
        std::vector<std::atomic<int>> finished(after.size());
        std::vector<int> violations(after.size(), 0);
        parallelForAfter(after, workers, [&](std::size_t i) {
            for (const std::size_t d : after[i])
                if (finished[d].load() == 0)
                    ++violations[i];
            if (i < 2)
                std::this_thread::sleep_for(std::chrono::milliseconds(30));
            finished[i].store(1);
        });
        for (std::size_t i = 0; i < after.size(); ++i) {
            EXPECT_EQ(finished[i].load(), 1) << "task " << i << ", " << workers << " workers";
            EXPECT_EQ(violations[i], 0)
                << "task " << i << " started early, " << workers << " workers";
        }
    }
}

TEST(ParallelForAfter, IndependentTasksOverlap) {
    // two independent 50 ms tasks on two workers: both are running at once
    std::atomic<int> running{0}, peak{0};
    parallelForAfter({{}, {}}, 2, [&](std::size_t) {
        const int now = ++running;
        int seen = peak.load();
        while (now > seen && !peak.compare_exchange_weak(seen, now)) {
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        --running;
    });
    EXPECT_EQ(peak.load(), 2);
}

TEST(ParallelForAfter, ADependantOfAFailedTaskStillRunsAndTheFirstErrorWins) {
    for (const int workers : {1, 2}) {
        bool dependantRan = false;
        try {
            parallelForAfter({{}, {0}}, workers, [&](std::size_t i) {
                if (i == 0)
                    throw std::runtime_error("first");
                dependantRan = true;
            });
            FAIL() << "no error";
        } catch (const std::runtime_error& e) {
            EXPECT_STREQ(e.what(), "first");
        }
        EXPECT_TRUE(dependantRan) << workers << " workers";
    }
}

TEST(ParallelForAfter, ADependencyOnALaterTaskIsALogicError) {
    int runs = 0;
    EXPECT_THROW(parallelForAfter({{1}, {}}, 2, [&](std::size_t) { ++runs; }), std::logic_error);
    EXPECT_EQ(runs, 0);
}

// The helpers are a persistent pool: the same helper thread serves later calls
// (its thread-local workspaces are reused), nested and concurrent calls finish.
TEST(ParallelFor, HelperThreadsPersistAcrossCalls) {
    // A helper's thread_local record survives from one call to the next only
    // if the thread does. The pool holds at most 7 helpers in this binary (the
    // largest request above is 8 workers), so over 20 calls some helper serves
    // in two calls; threads made afresh per call would never remember one.
    thread_local int lastCallServedHere = -1;
    const auto caller = std::this_thread::get_id();
    std::atomic<int> reused{0}, helped{0};
    for (int call = 0; call < 20; ++call)
        parallelFor(4, 2, [&, call](int) {
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
            if (std::this_thread::get_id() == caller)
                return;
            ++helped;
            if (lastCallServedHere >= 0 && lastCallServedHere != call)
                ++reused;
            lastCallServedHere = call;
        });
    EXPECT_GT(helped.load(), 0);
    EXPECT_GT(reused.load(), 0);
}

TEST(ParallelFor, NestedAndConcurrentCallsFinishWithEveryTaskOnce) {
    // 3 callers at once, each 6 outer tasks on 3 workers, each of which runs
    // 50 inner tasks on 2 workers: 900 inner runs, each exactly once.
    std::vector<std::atomic<int>> runs(3 * 6 * 50);
    std::vector<std::jthread> callers;
    for (int c = 0; c < 3; ++c)
        callers.emplace_back([&, c] {
            parallelFor(6, 3, [&](int outer) {
                parallelFor(50, 2, [&](int inner) {
                    ++runs[static_cast<std::size_t>((c * 6 + outer) * 50 + inner)];
                });
            });
        });
    callers.clear();  // joins
    for (const auto& r : runs)
        EXPECT_EQ(r.load(), 1);
}

}  // namespace
