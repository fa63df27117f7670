#include "curation_view.hpp"

// The Database tab's import: items from files, a folder, a manifest or a drop; the
// examination against the database (with review, or committed as examined); the review
// page; the commit. The work is srs/session/import_review.hpp's controllers.

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QEvent>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLineEdit>
#include <QListView>
#include <QMessageBox>
#include <QMimeData>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSplitter>
#include <QStackedWidget>
#include <QTableView>
#include <QTableWidget>
#include <QToolButton>
#include <QUrl>
#include <QVBoxLayout>
#include <QtConcurrent>
#include <iterator>
#include <optional>

#include "curation_commands.hpp"
#include "srs/database/database_parameters.hpp"
#include "srs/error.hpp"
#include "srs/features/feature_drawing.hpp"
#include "srs/image/image_io.hpp"
#include "srs/scene/scene_encoder.hpp"
#include "srs/session/scene_reencoding.hpp"
#include "srs/widgets/image_view.hpp"
#include "srs/widgets/mat_image.hpp"
#include "srs/widgets/scene_library_model.hpp"

namespace srs::studio {

/// What an import's background work gives back: the examined candidates (with review),
/// or the scenes committed (without review, streamed; or the review's commit).
struct CurationView::ImportOutcome {
    std::vector<ImportCandidate> candidates;
    std::vector<std::int64_t> ids;
    bool committing = false;  ///< the scenes were committed (no review, or the commit step)
    bool stopped = false;     ///< cancelled part-way
    QString error;            ///< a commit failed part-way (the committed scenes stay)
};

namespace {
QString framesText(const std::vector<std::filesystem::path>& frames) {
    QStringList out;
    for (const auto& f : frames)
        out << QString::fromStdString(f.filename().string());
    return out.join(QStringLiteral(" + "));
}
}  // namespace

bool CurationView::examine(const std::function<ImportItems()>& items) {
    try {
        startExamine(items());
        return true;
    } catch (const std::exception& e) {
        fail(QString::fromStdString(e.what()));
        return false;
    }
}

bool CurationView::importFiles(const QStringList& files) {
    return examine([&] { return importItemsFromFiles(files); });
}

bool CurationView::importFolder(const QString& folder, const FramePattern& pattern) {
    return examine([&] { return importItemsFromFolder(folder, pattern); });
}

bool CurationView::importDropped(const QStringList& paths) {
    return examine([&] { return importItemsFromDrop(paths); });
}

namespace {

/// The local files of a drag, or none when anything in it is not one.
QStringList localPaths(const QMimeData* mime) {
    QStringList paths;
    if (mime == nullptr || !mime->hasUrls())
        return paths;
    for (const QUrl& url : mime->urls()) {
        if (!url.isLocalFile())
            return {};
        paths << url.toLocalFile();
    }
    return paths;
}

}  // namespace

void CurationView::dragEnterEvent(QDragEnterEvent* event) {
    // Files are accepted while no import runs and a database is open.
    if (!busy_ && session_ && !localPaths(event->mimeData()).isEmpty())
        event->acceptProposedAction();
    else
        event->ignore();
}

void CurationView::dropEvent(QDropEvent* event) {
    const QStringList paths = localPaths(event->mimeData());
    if (busy_ || !session_ || paths.isEmpty()) {
        event->ignore();
        return;
    }
    event->acceptProposedAction();
    (void)importDropped(paths);
}

bool CurationView::importManifest(const QString& manifest) {
    try {
        startExamine(importItemsFromManifest(manifest));
        return true;
    } catch (const std::exception& e) {
        QString message = QString::fromStdString(e.what());
        if (!message.contains(manifest))
            message = manifest + QStringLiteral(": ") + message;
        fail(message);
        return false;
    }
}

void CurationView::startExamine(ImportItems items) {
    if (!session_ || !database_)
        throwBadInput("import: open or create a reference database first");
    if (busy_)
        throwBadInput("import: wait until the running import or re-encoding ends");
    skipped_ = items.skipped;
    committed_.clear();
    const int total = int(items.items.size());
    const QString title =
        tr("Examining %n scene(s): encoding, and asking the database whether "
           "each is a new place…",
           nullptr, total);
    // Imports are encoded with the database's own parameters, read now from the writing
    // connection (the shown database may not have caught up with an undo yet)
    const Parameters parameters = srs::databaseParameters(session_->database()).parameters;
    startBusy(title);
    const auto database = database_;
    const ImportPolicy policy = policy_;
    const QString path = session_->path();
    job_.setStepText([](int done, int all, const QString& name) {
        return tr("Examining %1 (%2 of %3)…").arg(name).arg(done + 1).arg(all);
    });
    job_.start<ImportOutcome>(
        title,
        [this, items = std::move(items.items), database, parameters, policy, path,
         total](const JobStep& step) {
            ImportOutcome out;
            out.committing = policy != ImportPolicy::Review;
            // Without review, each scene is committed as soon as it is examined (one
            // transaction each): a kill keeps every scene before it.
            ImportCommitter committer(path.toStdString());
            int committed = 0;
            const StudioImportReferences references(*database);
            std::size_t examined = 0;
            try {
                out.candidates =
                    ImportExaminer(&references, parameters)
                        .run(items, step, [&](ImportCandidate& c) {
                            ++examined;
                            if (!out.committing)
                                return;
                            c.add = c.error.empty() &&
                                    (policy == ImportPolicy::AddAll || !c.matchesExisting);
                            if (!c.add)
                                return;
                            out.ids.push_back(committer.add(c));
                            announceCommit(++committed, total, QString::fromStdString(c.name));
                        });
            } catch (const std::exception& e) {
                if (!out.committing)
                    throw;                                     // nothing was written: the job fails
                out.error = QString::fromStdString(e.what());  // the committed scenes stay
            }
            out.stopped = out.error.isEmpty() && examined < items.size();
            return out;
        },
        [this](ImportOutcome out) { importDone(std::move(out)); });
}

void CurationView::importDone(ImportOutcome out) {
    stopBusy();
    if (!out.committing) {  // examined, for the review
        candidates_ = std::move(out.candidates);
        if (out.stopped)
            return void(title_->setText(tr("Import cancelled; nothing was added")));
        examined();
        return;
    }
    if (!out.candidates.empty()) {  // an import without review
        candidates_ = std::move(out.candidates);
        reportStreamedImport();
    }
    std::vector<CurationSession::Handle> handles;
    for (const auto id : out.ids)
        handles.push_back(session_->handle(id));
    if (!handles.empty())
        session_->undoStack()->push(
            new SceneSetCommand(*session_, SceneSetCommand::Kind::Add, handles, true,
                                tr("Import %n scene(s)", nullptr, int(handles.size()))));
    candidates_.clear();
    pages_->setCurrentIndex(0);
    std::vector<std::int64_t> changed = session_->takeTouched();
    changed.insert(changed.end(), out.ids.begin(), out.ids.end());
    emit databaseChanged(session_->path(), changed);
    const QString message = out.stopped ? tr("Import cancelled after %n scene(s); those are kept",
                                             nullptr, int(out.ids.size()))
                                        : tr("Imported %n scene(s)", nullptr, int(out.ids.size()));
    title_->setText(message);
    if (!out.error.isEmpty())
        fail(out.error);
    else
        emit finished(message);
}

void CurationView::examined() {
    stopBusy();
    showReview();
}

void CurationView::reportStreamedImport() {
    for (const QString& s : skipped_)
        qWarning("srs-studio: import: skipped %s", qPrintable(s));
    for (const auto& c : candidates_) {
        if (!c.error.empty())
            qWarning("srs-studio: import: %s", c.error.c_str());
        else if (c.matchesExisting)
            qWarning("srs-studio: import: %s looks like the %s \"%s\" (G_cand %.3f, D_t %.3f)%s",
                     c.name.c_str(),
                     c.matchedCandidate >= 0 ? "scene imported before it" : "reference",
                     c.matchedReference.c_str(), c.trace.gCand, c.trace.dT,
                     c.add ? "; added anyway" : "; skipped");
    }
}

bool CurationView::reviewing() const {
    return pages_->currentIndex() == 1;
}

void CurationView::showReview() {
    const QSignalBlocker block(reviewTable_);
    reviewTable_->setRowCount(int(candidates_.size()));
    int matches = 0, importMatches = 0, errors = 0;
    for (int r = 0; r < int(candidates_.size()); ++r) {
        const auto& c = candidates_[std::size_t(r)];
        auto* add = new QTableWidgetItem;
        add->setFlags(c.error.empty()
                          ? Qt::ItemIsUserCheckable | Qt::ItemIsEnabled | Qt::ItemIsSelectable
                          : Qt::ItemIsSelectable);
        add->setCheckState(c.add ? Qt::Checked : Qt::Unchecked);
        reviewTable_->setItem(r, Add, add);
        reviewTable_->setItem(r, Name, new QTableWidgetItem(QString::fromStdString(c.name)));
        reviewTable_->setItem(r, Frames, new QTableWidgetItem(framesText(c.item.frames)));
        reviewTable_->setItem(
            r, Keypoints,
            new QTableWidgetItem(c.error.empty() ? QString::number(c.scene.cell.keypointCount())
                                                 : QString()));
        QString verdict;
        QColor colour(200, 240, 200);
        if (!c.error.empty()) {
            verdict = tr("cannot be encoded: %1").arg(QString::fromStdString(c.error));
            colour = QColor(250, 200, 200);
            ++errors;
        } else if (c.matchesExisting) {
            verdict = (c.matchedCandidate >= 0
                           ? tr("no — the SRS accepts “%1”, imported above (G_cand %2, D_t %3, "
                                "D_min %4%5)")
                           : tr("no — the SRS accepts “%1” (G_cand %2, D_t %3, D_min %4%5)"))
                          .arg(QString::fromStdString(c.matchedReference))
                          .arg(c.trace.gCand, 0, 'f', 3)
                          .arg(c.trace.dT, 0, 'f', 3)
                          .arg(c.trace.dMinUsed, 0, 'f', 3)
                          .arg(c.trace.ambiguous ? tr(", Δ_s empty: ambiguous") : QString());
            colour = QColor(255, 236, 110);
            ++(c.matchedCandidate >= 0 ? importMatches : matches);
        } else {
            verdict = c.trace.pi.empty() ? tr("yes — the database is empty")
                                         : tr("yes — the SRS rejects every reference (G_cand %1)")
                                               .arg(c.trace.gCand, 0, 'f', 3);
        }
        for (const auto& w : c.scene.cell.warnings)
            verdict += QStringLiteral(" ⚠ ") + QString::fromStdString(w);
        auto* v = new QTableWidgetItem(verdict);
        v->setBackground(colour);
        v->setToolTip(c.error.empty() ? QString::fromStdString(c.trace.explanation())
                                      : QString::fromStdString(c.error));
        reviewTable_->setItem(r, Verdict, v);
    }
    reviewTable_->resizeColumnsToContents();
    reviewTitle_->setText(
        tr("%n scene(s) examined: %1 match a reference already in the database, %2 a scene "
           "imported before them, %3 cannot be encoded. Check what to add.",
           nullptr, int(candidates_.size()))
            .arg(matches)
            .arg(importMatches)
            .arg(errors) +
        (skipped_.isEmpty()
             ? QString()
             : QStringLiteral("<br>") +
                   tr("Skipped files: %1").arg(skipped_.join(QStringLiteral("; ")))));
    pages_->setCurrentIndex(1);
    title_->setText(tr("Import review"));
    int first = -1;
    for (int r = 0; r < int(candidates_.size()) && first < 0; ++r)
        if (candidates_[std::size_t(r)].matchesExisting)
            first = r;
    reviewTable_->selectRow(first < 0 ? 0 : first);
    showReviewMatch(first < 0 ? 0 : first);
    emit finished(tr("Import examined: %1 of %2 match an existing reference")
                      .arg(matches + importMatches)
                      .arg(candidates_.size()));
}

void CurationView::showReviewMatch(int row) {
    if (row < 0 || row >= int(candidates_.size()) || !database_)
        return;
    const auto& c = candidates_[std::size_t(row)];
    try {
        const cv::Mat test = readImage(c.item.frames.front()).bgr;
        const bool ofDatabase = c.matchedIndex >= 0;
        const bool ofImport = c.matchedCandidate >= 0 && c.matchedCandidate < row;
        if (!c.matchesExisting || !c.comparison || (!ofDatabase && !ofImport)) {
            reviewMatch_->setImage(srs::widgets::matToImage(test));
            return;
        }
        // the matched reference's f1: a database scene, or an import above this one
        std::filesystem::path f1;
        if (ofDatabase) {
            const auto& paths = database_->scenes[std::size_t(c.matchedIndex)].framePaths;
            if (!paths.empty())
                f1 = paths.front();
        } else {
            f1 = candidates_[std::size_t(c.matchedCandidate)].item.frames.front();
        }
        const cv::Mat reference =
            f1.empty() ? cv::Mat(test.size(), test.type(), cv::Scalar::all(0)) : readImage(f1).bgr;
        std::vector<cv::Point2f> p1, p2;
        for (const auto& m : c.comparison->matching.rows) {
            p1.emplace_back(float(m.x1), float(m.y1));
            p2.emplace_back(float(m.x2), float(m.y2));
        }
        reviewMatch_->setImage(
            srs::widgets::matToImage(drawCorrespondences(test, reference, p1, p2)));
    } catch (const std::exception& e) {
        reviewMatch_->setImage({});
        title_->setText(QString::fromStdString(e.what()));
    }
}

void CurationView::setCandidateAdded(int index, bool add) {
    if (index < 0 || index >= int(candidates_.size()))
        return;
    candidates_[std::size_t(index)].add = add && candidates_[std::size_t(index)].error.empty();
    if (auto* item = reviewTable_->item(index, Add)) {
        const QSignalBlocker block(reviewTable_);
        item->setCheckState(candidates_[std::size_t(index)].add ? Qt::Checked : Qt::Unchecked);
    }
}

void CurationView::discardReview() {
    candidates_.clear();
    pages_->setCurrentIndex(0);
    refreshModel();
    emit finished(tr("Import discarded; nothing was added"));
}

void CurationView::commitReview() {
    if (!session_ || busy_)
        return;
    int total = 0;
    for (const auto& c : candidates_)
        total += c.add && c.error.empty() ? 1 : 0;
    if (total == 0) {
        discardReview();
        return;
    }
    const QString title = tr("Adding %n scene(s), one transaction each…", nullptr, total);
    startBusy(title);
    const QString path = session_->path();
    job_.setStepText([](int done, int all, const QString& name) {
        return tr("Adding %1 (%2 of %3)…").arg(name).arg(done + 1).arg(all);
    });
    job_.start<ImportOutcome>(
        title,
        [this, path, candidates = candidates_, total](const JobStep& step) {
            ImportOutcome out;
            out.committing = true;
            bool cancelled = false;
            try {
                out.ids = ImportCommitter(path.toStdString())
                              .run(
                                  candidates,
                                  [&](int done, int all, const std::string& name) {
                                      cancelled = !step(done, all, name);
                                      return !cancelled;
                                  },
                                  [&, done = 0](const std::string& name, std::int64_t) mutable {
                                      announceCommit(++done, total, QString::fromStdString(name));
                                  });
            } catch (const std::exception& e) {
                out.error = QString::fromStdString(e.what());  // the committed scenes stay
            }
            out.stopped = cancelled;
            return out;
        },
        [this](ImportOutcome out) { importDone(std::move(out)); });
}

}  // namespace srs::studio
