#pragma once
// The file dialogs of the studio and its widgets, in one place, so that none of them
// reads a reference database's bytes (open_database_files.hpp, docs/reliability.md).
//
// Qt's default icon provider tells a file's type from its content when its name says
// nothing: it opened foo.srsdb to find "SQLite database" for the Type column and
// closed it, and that close dropped the studio's SQLite locks on the database. The
// platform's own dialogs (GTK's, in this process) guess types the same way. So every
// dialog here is Qt's own widget dialog with NameOnlyIconProvider, which looks at names
// and stat() only, and a file chosen to be written is refused when it is a database's.
#include <QFileIconProvider>
#include <QString>
#include <QStringList>

class QWidget;

namespace srs::widgets {

/// Icons and type names from a file's name and kind (folder, file, link) only: never
/// its content, so listing a folder opens no file in it.
class NameOnlyIconProvider : public QFileIconProvider {
  public:
    using QFileIconProvider::icon;
    [[nodiscard]] QIcon icon(const QFileInfo& info) const override;
    [[nodiscard]] QString type(const QFileInfo& info) const override;
};

/// QFileDialog::getOpenFileName and its siblings, name-only. The provider must be set before
/// the dialog is given a folder or a selection (its constructor's would be typed by the
/// default provider), so no dialog is made elsewhere.
[[nodiscard]] QString openFileName(QWidget* parent, const QString& caption, const QString& dir = {},
                                   const QString& filter = {});
[[nodiscard]] QStringList openFileNames(QWidget* parent, const QString& caption,
                                        const QString& dir = {}, const QString& filter = {});
[[nodiscard]] QString existingDirectory(QWidget* parent, const QString& caption,
                                        const QString& dir = {});
/// A file to write: a database's file (one open here, or any named like one: .srsdb,
/// -wal, -shm, -journal) is refused with a message and the dialog asked again; empty
/// when cancelled. `selectedFilter`, when given, receives the filter chosen.
[[nodiscard]] QString saveFileName(QWidget* parent, const QString& caption, const QString& dir = {},
                                   const QString& filter = {}, QString* selectedFilter = nullptr);
/// The name of a new database (.srsdb added when missing): a database open here is refused.
[[nodiscard]] QString newDatabaseFileName(QWidget* parent, const QString& caption,
                                          const QString& dir = {}, const QString& filter = {});

/// The message that refuses `path` as a file to write, or empty when it may be written.
[[nodiscard]] QString databaseTargetRefusal(const QString& path, bool newDatabase = false);

}  // namespace srs::widgets
