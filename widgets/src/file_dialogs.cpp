#include "srs/widgets/file_dialogs.hpp"

#include <QApplication>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QMimeDatabase>
#include <memory>

#include "srs/error.hpp"
#include "srs/open_database_files.hpp"

namespace srs::widgets {

QIcon NameOnlyIconProvider::icon(const QFileInfo& info) const {
    if (info.isDir())
        return icon(QAbstractFileIconProvider::Folder);
    return icon(QAbstractFileIconProvider::File);
}

QString NameOnlyIconProvider::type(const QFileInfo& info) const {
    if (info.isDir())
        return QCoreApplication::translate("srs::widgets::FileDialogs", "Folder");
    if (hasDatabaseFileName(info.fileName().toStdString()))
        return QCoreApplication::translate("srs::widgets::FileDialogs", "srs reference database");
    // MatchExtension: the name's glob only; the default mode reads the file when the
    // name says nothing
    static const QMimeDatabase mimes;
    const QMimeType mime = mimes.mimeTypeForFile(info.fileName(), QMimeDatabase::MatchExtension);
    if (mime.isDefault())
        return QCoreApplication::translate("srs::widgets::FileDialogs", "File");
    return mime.comment().isEmpty() ? mime.name() : mime.comment();
}

namespace {

/// Qt's widget dialog (never the platform's) with the process's one NameOnlyIconProvider,
/// set before it lists anything: the constructor's directory and selection would fill its
/// model through the default provider, which reads the selected file (a database named in
/// the settings as the last one opened) to tell its type.
std::unique_ptr<QFileDialog> nameOnlyDialog(QWidget* parent, const QString& caption,
                                            const QString& dir, const QString& filter) {
    // made after the application and never destroyed before its dialogs
    static auto* const provider = new NameOnlyIconProvider;  // NOLINT: lives for the process
    auto dialog = std::make_unique<QFileDialog>(parent, caption);
    dialog->setOption(QFileDialog::DontUseNativeDialog, true);
    dialog->setIconProvider(provider);
    if (!filter.isEmpty())
        dialog->setNameFilters(filter.split(QStringLiteral(";;")));
    const QFileInfo start(dir);
    if (!dir.isEmpty() && start.isDir()) {
        dialog->setDirectory(start.absoluteFilePath());
    } else if (!dir.isEmpty()) {  // a file (or a name to be): its folder, and it selected
        dialog->setDirectory(start.absolutePath());
        dialog->selectFile(start.fileName());
    }
    return dialog;
}

QStringList run(QFileDialog& dialog) {
    if (dialog.exec() != QDialog::Accepted)
        return {};
    return dialog.selectedFiles();
}

QString chooseTarget(QWidget* parent, const QString& caption, const QString& dir,
                     const QString& filter, bool newDatabase, QString* selectedFilter) {
    QString start = dir;
    for (;;) {
        const auto dialog = nameOnlyDialog(parent, caption, start, filter);
        dialog->setAcceptMode(QFileDialog::AcceptSave);
        dialog->setFileMode(QFileDialog::AnyFile);
        const QStringList chosen = run(*dialog);
        if (chosen.isEmpty())
            return {};
        if (selectedFilter)
            *selectedFilter = dialog->selectedNameFilter();
        QString path = chosen.front();
        if (newDatabase && !path.endsWith(QLatin1String(".srsdb")))
            path += QStringLiteral(".srsdb");
        const QString refusal = databaseTargetRefusal(path, newDatabase);
        if (refusal.isEmpty())
            return path;
        QMessageBox::warning(parent, caption, refusal);
        start = QFileInfo(path).absolutePath();
    }
}

}  // namespace

QString openFileName(QWidget* parent, const QString& caption, const QString& dir,
                     const QString& filter) {
    const auto dialog = nameOnlyDialog(parent, caption, dir, filter);
    dialog->setFileMode(QFileDialog::ExistingFile);
    const QStringList chosen = run(*dialog);
    return chosen.isEmpty() ? QString() : chosen.front();
}

QStringList openFileNames(QWidget* parent, const QString& caption, const QString& dir,
                          const QString& filter) {
    const auto dialog = nameOnlyDialog(parent, caption, dir, filter);
    dialog->setFileMode(QFileDialog::ExistingFiles);
    return run(*dialog);
}

QString existingDirectory(QWidget* parent, const QString& caption, const QString& dir) {
    const auto dialog = nameOnlyDialog(parent, caption, dir, {});
    dialog->setFileMode(QFileDialog::Directory);
    dialog->setOption(QFileDialog::ShowDirsOnly, true);
    const QStringList chosen = run(*dialog);
    return chosen.isEmpty() ? QString() : chosen.front();
}

QString saveFileName(QWidget* parent, const QString& caption, const QString& dir,
                     const QString& filter, QString* selectedFilter) {
    return chooseTarget(parent, caption, dir, filter, false, selectedFilter);
}

QString newDatabaseFileName(QWidget* parent, const QString& caption, const QString& dir,
                            const QString& filter) {
    return chooseTarget(parent, caption, dir, filter, true, nullptr);
}

QString databaseTargetRefusal(const QString& path, bool newDatabase) {
    const std::filesystem::path p = path.toStdString();
    if (newDatabase) {
        if (const auto db = openDatabaseOf(p))
            return QCoreApplication::translate("srs::widgets::FileDialogs",
                                               "%1 is a reference database that is open; "
                                               "choose another name.")
                .arg(path);
        return {};
    }
    try {
        requireNotDatabaseTarget(p);
    } catch (const srs::Error& e) {
        return QString::fromStdString(e.what());
    }
    return {};
}

}  // namespace srs::widgets
