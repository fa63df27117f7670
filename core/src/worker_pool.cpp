// The persistent helper threads behind detail::parallelFor.
#include <algorithm>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>
#include <vector>

#include "srs/parallel_for.hpp"

namespace srs::detail {
namespace {

/// Threads live as long as the process, so their thread-local workspaces
/// (SURF's integral image and response maps) and malloc arenas are reused
/// from call to call: fresh threads per call cost thousands of page faults
/// per encoding. A job is on the queue only while it still wants helpers;
/// a helper takes it under the lock, so once the caller has withdrawn it and
/// seen its helpers finish, none can start it again.
class WorkerPool {
  public:
    ~WorkerPool() {
        {
            const std::lock_guard lock(mutex_);
            stopping_ = true;
        }
        wake_.notify_all();  // the jthreads join
    }

    void run(int helpers, const std::function<void()>& work) {
        Job job{&work, helpers, 0};
        {
            const std::lock_guard lock(mutex_);
            const auto wanted = static_cast<std::size_t>(std::min(helpers, kMaxThreads));
            while (threads_.size() < wanted)
                threads_.emplace_back([this] { serve(); });
            jobs_.push_back(&job);
        }
        wake_.notify_all();
        work();  // the caller works too
        std::unique_lock lock(mutex_);
        if (job.slots > 0) {  // withdraw what no helper took
            jobs_.erase(std::find(jobs_.begin(), jobs_.end(), &job));
            job.slots = 0;
        }
        finished_.wait(lock, [&] { return job.active == 0; });
    }

  private:
    struct Job {
        const std::function<void()>* work;
        int slots;   ///< helpers still wanted
        int active;  ///< helpers running it
    };
    static constexpr int kMaxThreads = 256;

    void serve() {
        std::unique_lock lock(mutex_);
        for (;;) {
            wake_.wait(lock, [&] { return stopping_ || !jobs_.empty(); });
            if (stopping_)
                return;
            Job* job = jobs_.front();
            if (--job->slots == 0)
                jobs_.pop_front();
            ++job->active;
            lock.unlock();
            (*job->work)();  // never throws: parallelFor's work catches per task
            lock.lock();
            if (--job->active == 0)
                finished_.notify_all();
        }
    }

    std::mutex mutex_;
    std::condition_variable wake_;
    std::condition_variable finished_;
    std::deque<Job*> jobs_;
    bool stopping_ = false;
    std::vector<std::jthread> threads_;  // last: joined first, while the rest still exists
};

WorkerPool& workerPool() {
    static WorkerPool pool;
    return pool;
}

}  // namespace

void runWithHelpers(int helpers, const std::function<void()>& work) {
    if (helpers <= 0) {
        work();
        return;
    }
    workerPool().run(helpers, work);
}

}  // namespace srs::detail
