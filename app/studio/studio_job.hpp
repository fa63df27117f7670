#pragma once
// The studio's one job runner: it runs a piece of background work (usually one of
// core's Qt-free controllers, srs/session) on Qt's thread pool, shows its progress and
// a Cancel button in one place, and hands the result back in the GUI thread, unless the
// job was superseded by a newer one or dropped meanwhile (a generation count).
//
//   job_.start(tr("Encoding…"), [=](const JobStep& step) { return controller.run(items, step); },
//              [this](Result r) { show(r); });
//
// The work gets a JobStep: each call reports (done, total, what) to the bar, and
// returns false once Cancel was pressed. An exception that leaves the work is handed to
// failed() with its message; the GUI thread never blocks on the work.
#include <QFuture>
#include <QFutureWatcher>
#include <QLabel>
#include <QObject>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QString>
#include <QtConcurrent/QtConcurrentRun>
#include <atomic>
#include <exception>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "srs/session/job_progress.hpp"

namespace srs::studio {

class StudioJob : public QObject {
    Q_OBJECT
  public:
    explicit StudioJob(QObject* parent = nullptr);
    /// Cancels the running work and waits for it: no worker outlives its job.
    ~StudioJob() override;
    StudioJob(const StudioJob&) = delete;
    StudioJob& operator=(const StudioJob&) = delete;

    /// The progress bar, Cancel button and title label this job drives (any may be null):
    /// shown while work runs, hidden after; Cancel calls cancel().
    void attach(QProgressBar* bar, QPushButton* cancelButton, QLabel* title = nullptr);
    /// How a step reads in the title label, e.g. "Encoding box (2 of 5)…"; none: the title
    /// stays the job's. Applies from the next start() on.
    using StepText = std::function<QString(int done, int total, const QString& what)>;
    void setStepText(StepText text) { nextStepText_ = std::move(text); }

    /// Starts `work` on the pool; `deliver(result)` runs in the GUI thread when it ends,
    /// unless another start() or drop() came first. A job still running is dropped.
    template <class Result>
    void start(const QString& title, std::function<Result(const JobStep&)> work,
               std::function<void(Result)> deliver) {
        auto state = begin(title);
        auto result = std::make_shared<std::optional<Result>>();
        auto error = std::make_shared<QString>();
        const JobStep step = stepOf(state);
        auto future = QtConcurrent::run([work = std::move(work), step, result, error] {
            try {
                result->emplace(work(step));
            } catch (const std::exception& e) {
                *error = QString::fromUtf8(e.what());
            } catch (...) {
                *error = QStringLiteral("internal error");
            }
        });
        watch(std::move(future), state, [this, deliver = std::move(deliver), result, error] {
            if (!error->isEmpty())
                emit failed(*error);
            else if (result->has_value() && deliver)
                deliver(std::move(**result));
        });
    }

    /// Asks the running work to stop: its next step returns false. The result it returns
    /// is still delivered (a prefix of the work; the work says it stopped).
    void cancel();
    /// The running work's result will not be delivered (its view moved on).
    void drop();
    [[nodiscard]] bool busy() const { return current_ != nullptr; }
    /// Cancel was pressed for the running work.
    [[nodiscard]] bool cancelRequested() const;
    /// Waits (turning the event loop) until no work runs; false on timeout.
    bool waitUntilIdle(int timeoutMs);

  signals:
    void started(const QString& title);
    /// From the work's steps, in the GUI thread; `done` never decreases within a job.
    void progress(int done, int total, const QString& what);
    /// The work threw: its message.
    void failed(const QString& message);
    /// After the result was delivered (or dropped, or failed).
    void idle();

  private:
    struct State {
        int generation = 0;
        std::atomic<bool> cancel{false};
    };
    std::shared_ptr<State> begin(const QString& title);
    JobStep stepOf(const std::shared_ptr<State>& state);
    void watch(QFuture<void> future, const std::shared_ptr<State>& state,
               std::function<void()> onFinished);
    void showProgress(int generation, int done, int total, const QString& what);
    void end();

    int generation_ = 0;
    std::shared_ptr<State> current_;      ///< the running work's; none: idle
    std::vector<QFuture<void>> running_;  ///< every worker not yet finished, superseded too
    std::unique_ptr<QFutureWatcher<void>> watcher_;
    QPointer<QProgressBar> bar_;
    QPointer<QPushButton> cancelButton_;
    QPointer<QLabel> title_;
    int lastDone_ = 0;
    StepText nextStepText_, stepText_;
};

}  // namespace srs::studio
