#include "studio_job.hpp"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QThread>
#include <algorithm>

namespace srs::studio {

StudioJob::StudioJob(QObject* parent) : QObject(parent) {}

StudioJob::~StudioJob() {
    if (current_)
        current_->cancel = true;
    watcher_.reset();
    for (auto& f : running_)
        f.waitForFinished();
}

void StudioJob::attach(QProgressBar* bar, QPushButton* cancelButton, QLabel* title) {
    bar_ = bar;
    cancelButton_ = cancelButton;
    title_ = title;
    if (cancelButton_)
        connect(cancelButton_, &QPushButton::clicked, this, &StudioJob::cancel);
}

std::shared_ptr<StudioJob::State> StudioJob::begin(const QString& title) {
    if (current_)
        current_->cancel = true;  // superseded: let it stop early, its result is dropped
    current_ = std::make_shared<State>();
    current_->generation = ++generation_;
    lastDone_ = 0;
    stepText_ = std::move(nextStepText_);
    nextStepText_ = {};
    if (bar_) {
        bar_->setRange(0, 0);  // busy until the first step says how much there is
        bar_->setValue(0);
        bar_->show();
    }
    if (cancelButton_) {
        cancelButton_->setEnabled(true);
        cancelButton_->show();
    }
    if (title_)
        title_->setText(title);
    emit started(title);
    return current_;
}

JobStep StudioJob::stepOf(const std::shared_ptr<State>& state) {
    return [this, state](int done, int total, const std::string& what) {
        const int generation = state->generation;
        const QString text = QString::fromStdString(what);
        QMetaObject::invokeMethod(
            this,
            [this, generation, done, total, text] { showProgress(generation, done, total, text); },
            Qt::QueuedConnection);
        return !state->cancel.load();
    };
}

void StudioJob::watch(QFuture<void> future, const std::shared_ptr<State>& state,
                      std::function<void()> onFinished) {
    running_.erase(std::remove_if(running_.begin(), running_.end(),
                                  [](const QFuture<void>& f) { return f.isFinished(); }),
                   running_.end());
    running_.push_back(future);
    watcher_ = std::make_unique<QFutureWatcher<void>>();
    connect(watcher_.get(), &QFutureWatcher<void>::finished, this,
            [this, state, onFinished = std::move(onFinished)] {
                if (state->generation != generation_)
                    return;  // superseded or dropped
                current_.reset();
                end();
                onFinished();
                if (!busy())  // deliver may have started the next job
                    emit idle();
            });
    watcher_->setFuture(future);
}

void StudioJob::showProgress(int generation, int done, int total, const QString& what) {
    if (generation != generation_)
        return;
    done = std::max(done, lastDone_);  // steps arrive in order; never show a step back
    lastDone_ = done;
    if (bar_) {
        bar_->setRange(0, std::max(total, 1));
        bar_->setValue(std::min(done, std::max(total, 1)));
    }
    if (title_ && stepText_ && done < total)
        title_->setText(stepText_(done, total, what));
    emit progress(done, total, what);
}

void StudioJob::end() {
    if (bar_)
        bar_->hide();
    if (cancelButton_)
        cancelButton_->hide();
}

void StudioJob::cancel() {
    if (current_)
        current_->cancel = true;
    if (cancelButton_)
        cancelButton_->setEnabled(false);
}

void StudioJob::drop() {
    ++generation_;
    if (!current_)
        return;
    current_->cancel = true;
    current_.reset();
    end();
    emit idle();
}

bool StudioJob::cancelRequested() const {
    return current_ && current_->cancel.load();
}

bool StudioJob::waitUntilIdle(int timeoutMs) {
    QElapsedTimer clock;
    clock.start();
    while (busy()) {
        if (clock.elapsed() > timeoutMs)
            return false;
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
        QThread::msleep(1);
    }
    return true;
}

}  // namespace srs::studio
