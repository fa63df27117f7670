// CurationView's edits (a field, the tags, a removal, a re-encoding), its busy state,
// and the interactive front ends (file dialogs, the rename and tag dialogs); the view's
// construction and library are in curation_view.cpp, its imports in curation_import.cpp.
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QUndoStack>
#include <algorithm>

#include "curation_commands.hpp"
#include "curation_view.hpp"
#include "srs/database/database_parameters.hpp"
#include "srs/database/frame_pattern.hpp"
#include "srs/error.hpp"
#include "srs/session/scene_reencoding.hpp"
#include "srs/widgets/file_dialogs.hpp"
#include "srs/widgets/scene_library_model.hpp"

namespace srs::studio {

bool CurationView::editField(std::int64_t id, SceneField field, const std::string& value) {
    if (!session_) {
        lastError_ = tr("no reference database is open");
        emit failed(lastError_);
        return false;
    }
    if (busy_) {
        lastError_ = tr("wait until the running import or re-encoding ends");
        emit failed(lastError_);
        return false;
    }
    const auto handle = session_->handle(id);
    std::string before;
    try {
        before = session_->field(handle, field);
        if (field == SceneField::Name) {
            if (value.empty())
                throwBadInput(session_->path().toStdString() + ": a scene needs a name");
            if (value != before && session_->database().findScene(value))
                throwBadInput(session_->path().toStdString() + ": a scene \"" + value +
                              "\" exists already");
        }
    } catch (const std::exception& e) {
        lastError_ = QString::fromStdString(e.what());
        emit failed(lastError_);
        return false;
    }
    if (before == value)
        return true;
    lastError_.clear();
    session_->undoStack()->push(new EditSceneCommand(*session_, handle, field, before, value));
    if (!session_->lastError().isEmpty() && lastError_.isEmpty())
        lastError_ = session_->lastError();
    return session_->field(handle, field) == value;
}

bool CurationView::renameScene(std::int64_t id, const QString& name) {
    return editField(id, SceneField::Name, name.trimmed().toStdString());
}

bool CurationView::setSceneTags(std::int64_t id, const QString& tags) {
    auto sorted = splitTags(tags);  // the database keeps tags sorted
    std::sort(sorted.begin(), sorted.end());
    return editField(id, SceneField::Tags, joinTags(sorted).toStdString());
}

bool CurationView::setSceneNotes(std::int64_t id, const QString& notes) {
    return editField(id, SceneField::Notes, notes.toStdString());
}

bool CurationView::setScenePlace(std::int64_t id, const QString& place) {
    return editField(id, SceneField::Place, place.trimmed().toStdString());
}

bool CurationView::removeScenes(const std::vector<std::int64_t>& ids) {
    if (!session_ || busy_ || ids.empty())
        return false;
    std::vector<CurationSession::Handle> handles;
    for (const auto id : ids)
        handles.push_back(session_->handle(id));
    const int before = int(session_->database().sceneCount());
    session_->undoStack()->push(
        new SceneSetCommand(*session_, SceneSetCommand::Kind::Remove, handles, false,
                            tr("Delete %n scene(s)", nullptr, int(ids.size()))));
    return int(session_->database().sceneCount()) == before - int(ids.size());
}

void CurationView::announceCommit(int done, int total, const QString& name) {
    // from the worker: the GUI thread records it, after the commit happened
    QMetaObject::invokeMethod(
        this,
        [this, done, total, name] {
            committed_ << name;
            emit sceneCommitted(done, total, name);
        },
        Qt::QueuedConnection);
}

void CurationView::fail(const QString& message) {
    lastError_ = message;
    title_->setText(message);
    emit failed(message);
}

void CurationView::startBusy(const QString& what) {
    busy_ = true;
    emit started(what);
}

void CurationView::stopBusy() {
    busy_ = false;
}

void CurationView::cancel() {
    if (busy_)
        job_.cancel();  // the job stops at its next step; a commit keeps what it committed
}

bool CurationView::reencodeScenes(const std::vector<std::int64_t>& ids,
                                  const Parameters& parameters) {
    if (!session_ || !database_ || busy_ || ids.empty()) {
        lastError_ = tr("re-encode: select scenes of an open database (and wait for running work)");
        emit failed(lastError_);
        return false;
    }
    // a database never mixes encodings: another encoding is for every scene at once
    // (counted and read on the writing connection: the shown database may lag an edit)
    const DatabaseParameters own = srs::databaseParameters(session_->database());
    if (ids.size() < session_->database().sceneCount() &&
        encodingHash(parameters) != encodingHash(own.parameters)) {
        QStringList keys;
        for (const auto& k : encodingDifferences(own.parameters, parameters))
            keys << QString::fromStdString(k);
        lastError_ = tr("re-encode: these parameters change the database's encoding (%1; the "
                        "database's parameters: %2). A database never mixes encodings: select "
                        "every scene to re-encode them all, or leave those keys as they are.")
                         .arg(keys.join(QStringLiteral(", ")), QString::fromStdString(own.profile));
        emit failed(lastError_);
        return false;
    }
    std::vector<ReencodeSource> sources;
    for (const auto id : ids) {
        const int index = database_->indexOf(QString::number(id));
        if (index < 0)
            continue;
        const auto& s = database_->scenes[std::size_t(index)];
        sources.push_back({id, s.name, {s.framePaths.begin(), s.framePaths.end()}});
    }
    const QString title =
        tr("Re-encoding %n scene(s) from their frames…", nullptr, int(sources.size()));
    startBusy(title);
    job_.setStepText([](int done, int all, const QString& name) {
        return tr("Re-encoding %1 (%2 of %3)…").arg(name).arg(done + 1).arg(all);
    });
    job_.start<ReencodeResult>(
        title,
        [reencoder = SceneReencoder(database_->path.toStdString(), parameters),
         sources](const JobStep& step) { return reencoder.run(sources, step); },
        [this](ReencodeResult result) { reencoded(std::move(result)); });
    return true;
}

void CurationView::reencoded(ReencodeResult result) {
    stopBusy();
    if (result.stopped)
        return void(title_->setText(tr("Re-encoding cancelled; nothing was changed")));
    std::vector<EncodingChange> changes;
    for (std::size_t i = 0; i < result.ids.size(); ++i) {
        const int index = database_->indexOf(QString::number(result.ids[i]));
        if (index < 0)
            continue;
        changes.push_back({session_->handle(result.ids[i]), database_->reference(index).cell,
                           result.cells[i], database_->parametersJson(index),
                           result.parametersJson});
    }
    // every scene with another encoding: the database's own parameters change with them
    std::optional<std::pair<StoredParameters, StoredParameters>> parameters;
    const auto stored = session_->database().storedParameters();
    const std::uint64_t hash = changes.empty() ? 0 : changes.front().after.parametersHash;
    if (!changes.empty() && changes.size() == session_->database().sceneCount() && stored &&
        stored->encodingHash != hash)
        parameters.emplace(*stored,
                           StoredParameters{result.parametersJson,
                                            hash,
                                            "re-encoded in the studio, formerly " + stored->profile,
                                            {}});
    session_->undoStack()->push(
        new ReencodeCommand(*session_, std::move(changes), std::move(parameters)));
    const QString message = tr("Re-encoded %n scene(s)", nullptr, int(result.ids.size()));
    title_->setText(message);
    emit finished(message);
}

// ---- the interactive front ends -------------------------------------------------

void CurationView::chooseAndImportFiles() {
    const QStringList files = srs::widgets::openFileNames(
        this, tr("Import a scene: one image, or two (f1 then f2, camera moved sideways)"), {},
        tr("Images (*.png *.jpg *.jpeg *.ppm *.pgm *.bmp *.tif *.tiff *.webp);;All files (*)"));
    if (!files.isEmpty())
        (void)importFiles(files);
}

void CurationView::chooseAndImportFolder() {
    const QString folder = srs::widgets::existingDirectory(this, tr("Import a folder of scenes"));
    if (folder.isEmpty())
        return;
    QDialog dialog(this);
    dialog.setWindowTitle(tr("Naming pattern"));
    auto* form = new QFormLayout(&dialog);
    auto* first = new QComboBox(&dialog);
    auto* second = new QComboBox(&dialog);
    first->setEditable(true);
    second->setEditable(true);
    for (const auto& preset : folderPatternPresets()) {
        first->addItem(QString::fromStdString(preset.first));
        second->addItem(QString::fromStdString(preset.second));
    }
    connect(first, &QComboBox::currentIndexChanged, second, &QComboBox::setCurrentIndex);
    form->addRow(
        new QLabel(tr("Globs over the paths inside the folder: * matches any run of characters "
                      "but '/', ? one; the first * names the scene. An empty f2 pattern: "
                      "single-frame scenes."),
                   &dialog));
    form->addRow(tr("f1"), first);
    form->addRow(tr("f2"), second);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
    connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    form->addRow(buttons);
    if (dialog.exec() == QDialog::Accepted)
        (void)importFolder(
            folder, {first->currentText().toStdString(), second->currentText().toStdString()});
}

void CurationView::chooseAndImportManifest() {
    const QString path = srs::widgets::openFileName(this, tr("Import the references of a manifest"),
                                                    {}, tr("Manifests (*.json);;All files (*)"));
    if (!path.isEmpty())
        (void)importManifest(path);
}

void CurationView::chooseAndReencode() {
    const auto ids = selectedIds();
    if (ids.empty() || !database_)
        return;
    const int index = database_->indexOf(QString::number(ids.front()));
    const Parameters current = database_->parameters(index);
    bool ok = false;
    const QString json = QInputDialog::getMultiLineText(
        this, tr("Re-encode %n scene(s)", nullptr, int(ids.size())),
        tr("The parameters of the new encoding (JSON; see docs/parameters.md):"),
        QString::fromStdString(toJson(current, 2)), &ok);
    if (!ok)
        return;
    try {
        (void)reencodeScenes(ids,
                             parametersFromJson(json.toStdString(), "the re-encoding parameters"));
    } catch (const std::exception& e) {
        fail(QString::fromStdString(e.what()));
    }
}

void CurationView::renameSelected() {
    const auto ids = selectedIds();
    if (ids.empty())
        return;
    const int row = model_->rowOf(ids.front());
    bool ok = false;
    const QString name =
        QInputDialog::getText(this, tr("Rename"), tr("New name:"), QLineEdit::Normal,
                              model_->entries()[std::size_t(row)].name, &ok);
    if (ok)
        (void)renameScene(ids.front(), name);
}

void CurationView::tagSelected() {
    const auto ids = selectedIds();
    if (ids.empty() || !session_)
        return;
    bool ok = false;
    const QString tags =
        QInputDialog::getText(this, tr("Tag %n scene(s)", nullptr, int(ids.size())),
                              tr("Tags to add (comma-separated):"), QLineEdit::Normal, {}, &ok);
    if (!ok || tags.trimmed().isEmpty())
        return;
    session_->undoStack()->beginMacro(tr("Tag %n scene(s)", nullptr, int(ids.size())));
    for (const auto id : ids) {
        const int row = model_->rowOf(id);
        if (row >= 0)
            (void)setSceneTags(id,
                               model_->entries()[std::size_t(row)].tags.join(QStringLiteral(", ")) +
                                   QStringLiteral(", ") + tags);
    }
    session_->undoStack()->endMacro();
}

void CurationView::removeSelected() {
    const auto ids = selectedIds();
    if (ids.empty())
        return;
    if (QMessageBox::question(this, tr("Delete scenes"),
                              tr("Delete %n scene(s) from the database? (Undo brings them back.)",
                                 nullptr, int(ids.size()))) == QMessageBox::Yes)
        (void)removeScenes(ids);
}

}  // namespace srs::studio
