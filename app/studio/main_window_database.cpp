// The main window's database: open, create, read again after an edit (only the
// changed scenes), and the built-in demo database.
#include <QFileInfo>
#include <QMessageBox>
#include <QPushButton>
#include <QTabWidget>
#include <exception>
#include <utility>

#include "curation_session.hpp"
#include "curation_view.hpp"
#include "demo_database.hpp"
#include "inspector_view.hpp"
#include "main_window.hpp"
#include "query_view.hpp"
#include "scene3d_view.hpp"
#include "session_log.hpp"
#include "srs/database/database_recovery.hpp"
#include "srs/error.hpp"
#include "srs/session/database_recalibration.hpp"
#include "srs/widgets/file_dialogs.hpp"
#include "stepper_view.hpp"
#include "studio_view.hpp"

namespace srs::studio {

namespace {

/// The error of reading the database at `path`, naming it.
QString databaseError(const QString& path, const std::exception& e) {
    const QString message = QString::fromStdString(e.what());
    return message.contains(path) ? message : path + QStringLiteral(": ") + message;
}

}  // namespace

bool MainWindow::openDatabase(const QString& path, bool interactive) {
    try {
        database_ = loadStudioDatabase(path);
    } catch (const srs::Error& e) {
        reportError(databaseError(path, e), interactive && e.kind() != ErrorKind::Corrupt);
        if (interactive && e.kind() == ErrorKind::Corrupt)
            offerRecovery(path, databaseError(path, e));
        return false;
    } catch (const std::exception& e) {
        reportError(databaseError(path, e), interactive);
        return false;
    }
    lastError_.clear();
    holdLostReported_.clear();
    setViewsDatabase();
    rememberRecent(QStringLiteral("database"), path);
    if (!viewChosen_)
        tabs_->setCurrentIndex(InspectorTab);
    titleFile_ = QFileInfo(path).fileName();
    setWindowTitle(tr("srs-studio — %1").arg(titleFile_));
    setStatus(tr("Opened %1: %2 reference scenes").arg(path).arg(database_->scenes.size()));
    return true;
}

void MainWindow::setViewsDatabase() {
    inspector_->setDatabase(database_);
    query_->setDatabase(database_);
    stepper_->setDatabase(database_);
    curation_->setDatabase(database_);
    scene3d_->setDatabase(database_);
}

bool MainWindow::createDatabase(const QString& path, bool interactive) {
    try {
        if (QFileInfo::exists(path))
            throw Error(ErrorKind::Io, path.toStdString() +
                                           ": the file exists; a new database never overwrites it");
        (void)CurationSession::create(path);
    } catch (const std::exception& e) {
        reportError(QString::fromStdString(e.what()), interactive);
        return false;
    }
    if (!openDatabase(path, interactive))
        return false;
    tabs_->setCurrentIndex(CurationTab);
    setStatus(tr("Created %1: import scenes with the Database tab").arg(path));
    return true;
}

bool MainWindow::reloadDatabase(const std::vector<std::int64_t>& changedIds) {
    if (!database_)
        return false;
    if (reloadJob_.busy()) {
        if (changedIds.empty())  // read it once more when this read ends
            reloadAll_ = true;
        reloadIds_.insert(changedIds.begin(), changedIds.end());
        return true;
    }
    const QString path = database_->path;
    setStatus(tr("Reading %1 again…").arg(path));
    // incremental: the previous database with the changed rows read again
    std::shared_ptr<const StudioDatabase> previous;
    if (!changedIds.empty())
        previous = database_;
    reloadJob_.start<Reloaded>(
        path,
        [path, previous, changedIds](const JobStep&) {
            Reloaded r;
            try {
                r.database = previous
                                 ? std::make_shared<const StudioDatabase>(*previous, changedIds)
                                 : loadStudioDatabase(path);
            } catch (const std::exception& e) {
                r.error = databaseError(path, e);
            }
            return r;
        },
        [this, path](Reloaded r) {
            if (database_ && database_->path == path) {  // not replaced by another meanwhile
                if (r.database) {
                    database_ = r.database;
                    setViewsDatabase();
                    setStatus(tr("%1: %2 reference scenes")
                                  .arg(database_->path)
                                  .arg(database_->scenes.size()));
                    if (!reloadPending())  // the last read of a run of edits
                        (void)recalibrateDatabase();
                } else {
                    reportError(r.error, isVisible() && !headless_);
                }
            }
            if (reloadPending()) {
                const bool all = std::exchange(reloadAll_, false);
                const std::vector<std::int64_t> ids(reloadIds_.begin(), reloadIds_.end());
                reloadIds_.clear();
                (void)reloadDatabase(all ? std::vector<std::int64_t>{} : ids);
            }
        });
    return true;
}

bool MainWindow::checkDatabaseHold(bool interactive) {
    if (!database_)
        return true;
    const auto problem = database_->holdProblem();
    if (!problem)
        return true;
    reportHoldLost(QString::fromStdString(*problem), interactive);
    return false;
}

void MainWindow::reportHoldLost(const QString& detail, bool interactive) {
    const QString path = database_ ? database_->path : QString();
    const QString message =
        tr("Another program broke the studio's hold on %1: your last edit was not saved, and "
           "the studio writes nothing more to it. Reopen the database (File ▸ Reopen "
           "database) to go on.")
            .arg(path);
    lastError_ = message + QStringLiteral(" (") + detail + QStringLiteral(")");
    setStatus(message);
    if (holdLostReported_ == path)  // said once per opening; the log keeps every refusal
        return;
    holdLostReported_ = path;
    log_->add(SessionLog::Kind::Error, tr("studio"), lastError_);
    if (!headless_)
        qWarning("srs-studio: %s", qPrintable(lastError_));
    if (!interactive)
        return;
    QMessageBox box(QMessageBox::Critical, tr("srs-studio"), message, QMessageBox::Close, this);
    box.setInformativeText(detail);
    QPushButton* reopen = box.addButton(tr("Reopen"), QMessageBox::AcceptRole);
    box.exec();
    if (box.clickedButton() == reopen)
        (void)reopenDatabase(true);
}

bool MainWindow::reopenDatabase(bool interactive) {
    if (!database_)
        return false;
    const QString path = database_->path;
    (void)waitUntilIdle(60000);  // the workers' connections close with their jobs
    database_.reset();
    setViewsDatabase();  // every view, the curation's writing connection included, lets go
    return openDatabase(path, interactive);
}

void MainWindow::offerRecovery(const QString& path, const QString& problem) {
    QMessageBox box(QMessageBox::Warning, tr("srs-studio"), problem, QMessageBox::Cancel, this);
    box.setInformativeText(
        tr("Recover every scene that can still be read into a new database? The damaged file "
           "is only read, never changed."));
    QPushButton* recover = box.addButton(tr("Recover…"), QMessageBox::AcceptRole);
    box.exec();
    if (box.clickedButton() != recover)
        return;
    const QFileInfo damaged(path);
    const QString to = srs::widgets::newDatabaseFileName(this, tr("Recovered database"),
                                                         damaged.absolutePath() + QLatin1Char('/') +
                                                             damaged.completeBaseName() +
                                                             QStringLiteral("-recovered.srsdb"),
                                                         tr("Reference databases (*.srsdb)"));
    if (!to.isEmpty())
        (void)recoverDatabase(path, to, true);
}

bool MainWindow::recoverDatabase(const QString& from, const QString& to, bool interactive) {
    if (recoveryJob_.busy())
        return false;
    setStatus(tr("Recovering the scenes of %1 into %2…").arg(from, to));
    recoveryJob_.start<DatabaseRecovery>(
        tr("Recovering"),
        [from, to](const JobStep& step) {
            // a cancel stops it, and no half-made copy is left
            return srs::recoverDatabase(from.toStdString(), to.toStdString(),
                                        [&step](std::size_t done, std::size_t total) {
                                            return step(int(done), int(total), {});
                                        });
        },
        [this, interactive](DatabaseRecovery r) {
            const QString made = QString::fromStdString(r.to.string());
            if (r.cancelled) {
                setStatus(tr("Recovery into %1 cancelled: nothing was kept").arg(made));
                return;
            }
            QString message = tr("Recovered %1 of %2 scenes of %3 into %4.")
                                  .arg(r.recovered.size())
                                  .arg(r.recovered.size() + r.lost.size())
                                  .arg(QString::fromStdString(r.from.string()), made);
            QStringList lost;
            for (const auto& s : r.lost)
                lost << tr("scene %1 (\"%2\"): %3")
                            .arg(s.id)
                            .arg(QString::fromStdString(s.name), QString::fromStdString(s.why));
            if (!lost.isEmpty())
                message += QLatin1Char(' ') +
                           tr("Could not read: %1").arg(lost.join(QStringLiteral("; ")));
            log_->add(SessionLog::Kind::Info, tr("studio"), message);
            if (interactive && !headless_)
                QMessageBox::information(this, tr("srs-studio"), message);
            if (openDatabase(made, interactive))
                setStatus(message);
        });
    return true;
}

bool MainWindow::recalibrateDatabase() {
    if (!database_ || database_->scenes.empty() ||
        !database_->databaseParameters().parameters.decision.calibrated)
        return false;
    if (calibrationJob_.busy()) {
        recalibrateAgain_ = true;  // once more when this one ends: it may have missed the edit
        return true;
    }
    const QString path = database_->path;
    setStatus(tr("Bringing the decision calibration of %1 up to date…").arg(path));
    calibrationJob_.start<DatabaseRecalibration>(
        tr("Calibrating"),
        [path](const JobStep& step) {
            return srs::recalibrateDatabase(std::filesystem::path(path.toStdString()), step);
        },
        [this, path](DatabaseRecalibration r) {
            if (r.stopped)
                setStatus(tr("Calibration of %1 cancelled: the stored one is unchanged, and the "
                             "next query brings it up to date")
                              .arg(path));
            else if (r.calibrated)
                setStatus(tr("Decision calibration of %1 up to date: %2 comparisons, %3 of them "
                             "reused")
                              .arg(path)
                              .arg(r.calibration.comparisons.size())
                              .arg(r.calibration.reused));
            if (std::exchange(recalibrateAgain_, false))
                (void)recalibrateDatabase();
        });
    return true;
}

bool MainWindow::openDemoDatabase(const QString& path) {
    const QString target = path.isEmpty() ? defaultDemoDatabasePath() : path;
    if (QFileInfo::exists(target)) {
        const bool ok = openDatabase(target, isVisible() && !headless_);
        if (ok && !viewChosen_)
            tabs_->setCurrentIndex(InspectorTab);
        return ok;
    }
    if (demoJob_.busy())
        return true;  // already building
    demoPath_ = target;
    setStatus(tr("Building the demo database %1 from the opencv-doc photos…").arg(target));
    demoJob_.start<bool>(
        target, [target](const JobStep& step) { return buildDemoDatabase(target, step); },
        [this](bool built) {
            if (!built) {
                setStatus(tr("Demo database cancelled; nothing was written to %1").arg(demoPath_));
                return;
            }
            if (openDatabase(demoPath_, isVisible() && !headless_) && !viewChosen_)
                tabs_->setCurrentIndex(InspectorTab);
        });
    return true;
}

void MainWindow::cancelDemoBuild() {
    demoJob_.cancel();
}

}  // namespace srs::studio
