// Issue 33: no edit is ever lost beside file dialogs and other processes.
//
// The sequence that lost edits and damaged a database: the studio has a database open;
// its File ▸ Open database… dialog lists the database's folder with the Type column
// (Qt's default icon provider opened the .srsdb to tell its type, and that close dropped
// the studio's SQLite locks); `srs db list` then closed as "the last connection" and
// deleted the WAL; the studio's next edit went into the deleted file; a kill lost it.
//
// Here the studio (this executable, run again as a child with --hold-child, a real
// MainWindow offscreen) opens a copy of a small database and lists its folder through
// its own action's dialog; `srs db list` and `srs db tag` read and write it; the studio
// renames a scene; the child is killed (SIGKILL). Afterwards integrity_check is "ok",
// the child held no deleted file, and both sides' edits are there. SRS_HOLD_REPEATS
// (default 3) repeats it; docs/reliability.md gives the count of the 100-repeat run.
#include <sqlite3.h>
#include <QAction>
#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileDialog>
#include <QFileSystemModel>
#include <QProcess>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>
#include <filesystem>
#include <iostream>
#include <string>

#include "cli_runner.hpp"
#include "curation_view.hpp"
#include "main_window.hpp"
#include "srs/database/reference_database.hpp"

namespace {

void say(const QString& line) {
    std::cout << line.toStdString() << std::endl;  // a line, flushed
}

/// The child: a studio window on `dbPath` whose File ▸ Open database… dialog lists the
/// database's folder in detail (Type column) until the database's row has its type; then
/// it takes commands from stdin: "rename ID NAME", "hold".
int runHoldChild(const QString& dbPath) {
    srs::studio::MainWindow window;
    window.setHeadless(true);
    window.resize(1000, 700);
    window.show();
    if (!window.openDatabase(dbPath, false)) {
        say(QStringLiteral("error ") + window.lastError());
        return 3;
    }
    auto* open = window.findChild<QAction*>(QStringLiteral("openDatabaseAction"));
    if (!open) {
        say(QStringLiteral("error no openDatabaseAction"));
        return 3;
    }
    const QString folder = QFileInfo(dbPath).absolutePath();
    QString listedType;
    QElapsedTimer typed;
    QTimer poll;
    poll.setInterval(20);
    QObject::connect(&poll, &QTimer::timeout, [&] {
        auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget());
        if (!dialog)
            return;
        if (dialog->directory().absolutePath() != folder) {
            dialog->setViewMode(QFileDialog::Detail);
            dialog->setDirectory(folder);
        }
        auto* model = dialog->findChild<QFileSystemModel*>();
        if (!model)
            return;
        const QModelIndex row = model->index(QFileInfo(dbPath).absoluteFilePath(), 2);
        const QString type = model->data(row).toString();  // the Type column
        if (type.isEmpty())
            return;
        if (!typed.isValid())
            typed.start();
        if (typed.elapsed() < 300)  // the gatherer types the folder's other files too
            return;
        listedType = type;
        poll.stop();
        dialog->reject();
    });
    poll.start();
    QTimer::singleShot(0, open, &QAction::trigger);  // the dialog's exec() runs in here
    QElapsedTimer clock;
    clock.start();
    while (listedType.isEmpty() && clock.elapsed() < 60000)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    if (listedType.isEmpty()) {
        say(QStringLiteral("error the dialog never listed the database's type"));
        return 3;
    }
    QCoreApplication::processEvents();
    say(QStringLiteral("ready ") + listedType);
    std::string line;
    while (std::getline(std::cin, line)) {
        const QStringList words = QString::fromStdString(line).split(QLatin1Char(' '));
        if (words.size() == 3 && words[0] == QLatin1String("rename")) {
            const bool ok = window.curation()->renameScene(words[1].toLongLong(), words[2]);
            say(ok ? QStringLiteral("renamed ok")
                   : QStringLiteral("renamed refused ") + window.curation()->lastError());
        } else if (words[0] == QLatin1String("hold")) {
            const auto problem = window.database()->holdProblem();
            say(problem ? QStringLiteral("hold broken ") + QString::fromStdString(*problem)
                        : QStringLiteral("hold ok"));
        }
        QCoreApplication::processEvents();
    }
    return 0;
}

/// The next line of `p`'s stdout (without the newline); empty after the timeout.
QString readLine(QProcess& p, int timeoutMs = 120000) {
    QElapsedTimer clock;
    clock.start();
    while (!p.canReadLine() && clock.elapsed() < timeoutMs && p.state() == QProcess::Running)
        p.waitForReadyRead(50);
    return p.canReadLine() ? QString::fromUtf8(p.readLine()).trimmed() : QString();
}

/// The descriptors of process `pid` that name a deleted file of `db` (the link's own text,
/// which ends in " (deleted)": QFile::symLinkTarget would drop it).
QStringList deletedFilesHeld(qint64 pid, const QString& db) {
    QStringList out;
    std::error_code ec;
    const std::filesystem::path fds = "/proc/" + std::to_string(pid) + "/fd";
    for (std::filesystem::directory_iterator it(fds, ec), end; !ec && it != end; it.increment(ec)) {
        std::error_code linkError;
        const QString link = QString::fromStdString(read_symlink(it->path(), linkError).string());
        if (!linkError && link.startsWith(db) && link.endsWith(QLatin1String(" (deleted)")))
            out << link;
    }
    return out;
}

/// PRAGMA integrity_check's rows, joined.
QString integrity(const QString& db) {
    sqlite3* raw = nullptr;
    QString out;
    if (sqlite3_open_v2(db.toUtf8().constData(), &raw, SQLITE_OPEN_READONLY, nullptr) ==
        SQLITE_OK) {
        sqlite3_stmt* s = nullptr;
        sqlite3_prepare_v2(raw, "PRAGMA integrity_check", -1, &s, nullptr);
        while (s && sqlite3_step(s) == SQLITE_ROW)
            out += QString::fromUtf8(reinterpret_cast<const char*>(sqlite3_column_text(s, 0))) +
                   QLatin1Char(' ');
        sqlite3_finalize(s);
    } else {
        out = QStringLiteral("cannot open");
    }
    sqlite3_close(raw);
    return out.trimmed();
}

}  // namespace

class StudioDatabaseHoldTest : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    QString base_;
    std::int64_t boxId_ = 0;

  private slots:
    void initTestCase() {
        QVERIFY(dir_.isValid());
        base_ = dir_.filePath(QStringLiteral("base.srsdb"));
        const QString samples = QStringLiteral(SRS_OPENCV_SAMPLES);
        QCOMPARE(runSrs({QStringLiteral("db"), QStringLiteral("create"), base_}).exitCode, 0);
        for (const auto& [file, name] :
             {std::pair{QStringLiteral("box.png"), QStringLiteral("box")},
              std::pair{QStringLiteral("box_in_scene.png"), QStringLiteral("scene")}}) {
            const CliRun add =
                runSrs({QStringLiteral("db"), QStringLiteral("add"), base_,
                        samples + QLatin1Char('/') + file, QStringLiteral("--name"), name});
            QVERIFY2(add.exitCode == 0, add.err.constData());
        }
        boxId_ = *srs::ReferenceDatabase::open(base_.toStdString()).findScene("box");
    }

    /// The sequence of the issue, SRS_HOLD_REPEATS times (default 3).
    void dialogBesideOtherProcessesLosesNoEdit() {
        const int repeats = qEnvironmentVariableIntValue("SRS_HOLD_REPEATS") > 0
                                ? qEnvironmentVariableIntValue("SRS_HOLD_REPEATS")
                                : 3;
        int lost = 0, damaged = 0, deletedHeld = 0;
        for (int r = 0; r < repeats; ++r) {
            const QString folder = dir_.filePath(QStringLiteral("run%1").arg(r));
            QVERIFY(QDir().mkpath(folder));
            const QString db = folder + QStringLiteral("/s.srsdb");
            QVERIFY(QFile::copy(base_, db));
            QFile other(folder + QStringLiteral("/notes.txt"));  // the folder lists more than it
            QVERIFY(other.open(QIODevice::WriteOnly));
            other.write("x");
            other.close();

            QProcess studio;
            studio.setProcessChannelMode(QProcess::ForwardedErrorChannel);
            studio.start(QCoreApplication::applicationFilePath(),
                         {QStringLiteral("--hold-child"), db});
            QVERIFY(studio.waitForStarted());
            const QString ready = readLine(studio);
            QVERIFY2(ready.startsWith(QLatin1String("ready ")), qPrintable(ready));
            if (r == 0)
                qInfo("the dialog's Type column says \"%s\"", qPrintable(ready.mid(6)));

            // other processes read and write the database
            QCOMPARE(runSrs({QStringLiteral("db"), QStringLiteral("list"), db}).exitCode, 0);
            const QString tag = QStringLiteral("tagged_run_%1").arg(r);
            QCOMPARE(runSrs({QStringLiteral("db"), QStringLiteral("tag"), db,
                             QStringLiteral("scene"), tag})
                         .exitCode,
                     0);
            // the studio edits
            const QString name = QStringLiteral("box_renamed_%1").arg(r);
            studio.write(QStringLiteral("rename %1 %2\n").arg(boxId_).arg(name).toUtf8());
            const QString renamed = readLine(studio);
            QVERIFY2(renamed == QLatin1String("renamed ok"), qPrintable(renamed));
            QCOMPARE(runSrs({QStringLiteral("db"), QStringLiteral("list"), db}).exitCode, 0);
            studio.write("hold\n");
            const QString hold = readLine(studio);
            QVERIFY2(hold == QLatin1String("hold ok"), qPrintable(hold));
            const QStringList held = deletedFilesHeld(studio.processId(), db);
            deletedHeld += int(held.size());
            studio.kill();  // SIGKILL on Unix
            QVERIFY(studio.waitForFinished(10000));

            const QString check = integrity(db);
            if (check != QLatin1String("ok"))
                ++damaged;
            const CliRun list = runSrs(
                {QStringLiteral("db"), QStringLiteral("list"), db, QStringLiteral("--json")});
            const QString listed = QString::fromUtf8(list.out);
            if (!listed.contains(name) || !listed.contains(tag))
                ++lost;
            QVERIFY2(held.isEmpty(), qPrintable(held.join(QLatin1Char(' '))));
            QVERIFY2(check == QLatin1String("ok"), qPrintable(check));
            QVERIFY2(listed.contains(name), qPrintable(name + QStringLiteral(" lost: ") + listed));
            QVERIFY2(listed.contains(tag), qPrintable(tag + QStringLiteral(" lost: ") + listed));
        }
        qInfo("%d repeats: %d deleted files held open, %d integrity errors, %d lost edits", repeats,
              deletedHeld, damaged, lost);
    }
};

int main(int argc, char** argv) {
    if (argc >= 3 && std::string(argv[1]) == "--hold-child") {
        QApplication app(argc, argv);
        return runHoldChild(QString::fromLocal8Bit(argv[2]));
    }
    QApplication app(argc, argv);
    StudioDatabaseHoldTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "test_studio_database_hold.moc"
