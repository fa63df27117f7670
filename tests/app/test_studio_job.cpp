// The studio's job runner (app/studio/studio_job.hpp): work runs off the GUI thread,
// its steps reach the bar in order and never go back, Cancel makes the next step
// return false, a newer start drops the older result, a throw is reported by its
// message, and the bar and Cancel button are shown only while work runs.
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QThread>
#include <QtTest>
#include <atomic>
#include <thread>

#include "studio_job.hpp"

using srs::JobStep;
using srs::studio::StudioJob;

class StudioJobTest : public QObject {
    Q_OBJECT
  private slots:
    void stepsArriveInOrderAndTheResultInTheGuiThread() {
        QWidget window;
        auto* bar = new QProgressBar(&window);
        auto* cancel = new QPushButton(&window);
        auto* title = new QLabel(&window);
        window.show();
        StudioJob job;
        job.attach(bar, cancel, title);
        job.setStepText([](int done, int total, const QString& what) {
            return QStringLiteral("%1 %2/%3").arg(what).arg(done + 1).arg(total);
        });
        std::vector<int> seen;
        connect(&job, &StudioJob::progress, this,
                [&](int done, int, const QString&) { seen.push_back(done); });
        QThread* workThread = nullptr;
        int delivered = -1;
        QThread* deliverThread = nullptr;
        job.start<int>(
            QStringLiteral("counting"),
            [&](const JobStep& step) {
                workThread = QThread::currentThread();
                for (int i = 0; i < 50; ++i)
                    if (!step(i, 50, "item"))
                        return -1;
                step(50, 50, "");
                return 50;
            },
            [&](int r) {
                delivered = r;
                deliverThread = QThread::currentThread();
            });
        QVERIFY(job.busy());
        QVERIFY(bar->isVisible() && cancel->isVisible());
        QVERIFY(job.waitUntilIdle(10000));
        QCOMPARE(delivered, 50);
        QCOMPARE(deliverThread, QThread::currentThread());
        QVERIFY(workThread != QThread::currentThread());
        QCOMPARE(int(seen.size()), 51);
        for (std::size_t i = 1; i < seen.size(); ++i)
            QVERIFY(seen[i - 1] <= seen[i]);
        QVERIFY(!bar->isVisible() && !cancel->isVisible());
        QCOMPARE(title->text(), QStringLiteral("item 50/50"));  // the last step before the end
    }

    void cancelStopsTheWorkAtItsNextStep() {
        QPushButton cancel;
        StudioJob job;
        job.attach(nullptr, &cancel);
        std::atomic<int> steps{0};
        std::atomic<bool> running{false};
        int delivered = -1;
        job.start<int>(
            QStringLiteral("endless"),
            [&](const JobStep& step) {
                running = true;
                int i = 0;
                while (step(i, 1000000, "")) {  // stops only when cancelled
                    ++i;
                    ++steps;
                    std::this_thread::sleep_for(std::chrono::milliseconds(1));
                }
                return i;
            },
            [&](int r) { delivered = r; });
        QTRY_VERIFY_WITH_TIMEOUT(running && steps > 3, 10000);
        cancel.click();  // the button is wired to cancel()
        QVERIFY(job.cancelRequested());
        QVERIFY(job.waitUntilIdle(10000));
        QVERIFY2(delivered > 3 && delivered < 1000000, qPrintable(QString::number(delivered)));
    }

    void aNewerStartDropsTheOlderResult() {
        StudioJob job;
        std::vector<int> delivered;
        std::atomic<bool> release{false};
        job.start<int>(
            QStringLiteral("old"),
            [&](const JobStep&) {
                while (!release)
                    std::this_thread::sleep_for(std::chrono::milliseconds(1));
                return 1;
            },
            [&](int r) { delivered.push_back(r); });
        job.start<int>(
            QStringLiteral("new"), [&](const JobStep&) { return 2; },
            [&](int r) { delivered.push_back(r); });
        release = true;
        QVERIFY(job.waitUntilIdle(10000));
        QTest::qWait(50);  // the old one's finish, had it been delivered
        QCOMPARE(delivered, std::vector<int>{2});
        // drop(): the running work's result is not delivered
        release = false;
        job.start<int>(
            QStringLiteral("dropped"),
            [&](const JobStep&) {
                while (!release)
                    std::this_thread::sleep_for(std::chrono::milliseconds(1));
                return 3;
            },
            [&](int r) { delivered.push_back(r); });
        job.drop();
        QVERIFY(!job.busy());
        release = true;
        QTest::qWait(100);
        QCOMPARE(delivered, std::vector<int>{2});
    }

    void aThrowIsReportedByItsMessage() {
        StudioJob job;
        QString message;
        bool delivered = false;
        connect(&job, &StudioJob::failed, this, [&](const QString& m) { message = m; });
        job.start<int>(
            QStringLiteral("failing"),
            [](const JobStep&) -> int { throw std::runtime_error("f.png: no such file"); },
            [&](int) { delivered = true; });
        QVERIFY(job.waitUntilIdle(10000));
        QCOMPARE(message, QStringLiteral("f.png: no such file"));
        QVERIFY(!delivered);
    }

    void destroyingTheJobWaitsForItsWorker() {
        std::atomic<bool> finished{false};
        {
            StudioJob job;
            job.start<int>(QStringLiteral("slow"),
                           [&](const JobStep& step) {
                               for (int i = 0; i < 200 && step(i, 200, ""); ++i)
                                   std::this_thread::sleep_for(std::chrono::milliseconds(1));
                               finished = true;
                               return 0;
                           },
                           {});
        }  // cancels and waits
        QVERIFY(finished);
    }
};

QTEST_MAIN(StudioJobTest)
#include "test_studio_job.moc"
