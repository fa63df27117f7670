#pragma once
// The scenes of a reference database as a Qt model for curation: one row
// per scene with its thumbnail (decoration of the name column), place, tags,
// N_d, depth, frames, notes and creation time; and a filter proxy that keeps
// the rows whose name, place, tags or notes contain a text and that carry a tag.
#include <QAbstractTableModel>
#include <QHash>
#include <QImage>
#include <QSortFilterProxyModel>
#include <QStringList>
#include <cstdint>
#include <functional>
#include <vector>

namespace srs::widgets {

struct SceneLibraryEntry {
    std::int64_t id = 0;
    QString name;
    QString place;
    QStringList tags;
    QString notes;
    QStringList frames;
    QString created;
    int keypoints = 0;  ///< N_d over H, S, V
    bool hasDepth = true;
    QImage thumbnail;  ///< null: asked of the thumbnail source when the row is shown
};

class SceneLibraryModel : public QAbstractTableModel {
    Q_OBJECT
  public:
    enum Column { Name, Place, Tags, Keypoints, Depth, Frames, Notes, Created, ColumnCount };
    static constexpr int IdRole = Qt::UserRole + 1;    ///< the scene's database id (qint64)
    static constexpr int SortRole = Qt::UserRole + 2;  ///< numbers sort as numbers

    explicit SceneLibraryModel(QObject* parent = nullptr);
    void setEntries(std::vector<SceneLibraryEntry> entries);
    /// Where the thumbnails of entries without one come from, by scene id: called
    /// when a row is first shown, and cached until setEntries (a library of 10,000
    /// scenes reads only the thumbnails it shows).
    void setThumbnailSource(std::function<QImage(std::int64_t)> source);
    [[nodiscard]] const std::vector<SceneLibraryEntry>& entries() const { return entries_; }
    /// Row of scene `id`, or -1.
    [[nodiscard]] int rowOf(std::int64_t id) const;
    /// Every tag of the library, sorted, once.
    [[nodiscard]] QStringList allTags() const;

    [[nodiscard]] int rowCount(const QModelIndex& parent = {}) const override;
    [[nodiscard]] int columnCount(const QModelIndex& parent = {}) const override;
    [[nodiscard]] QVariant data(const QModelIndex& index, int role) const override;
    [[nodiscard]] QVariant headerData(int section, Qt::Orientation orientation,
                                      int role) const override;

    /// Headers and texts in the current language: emits headerDataChanged and
    /// dataChanged (also on QEvent::LanguageChange reaching the model).
    void retranslate();
    bool event(QEvent* event) override;

  private:
    std::vector<SceneLibraryEntry> entries_;
    std::function<QImage(std::int64_t)> thumbnailSource_;
    mutable QHash<qint64, QIcon> icons_;
};

class SceneFilterProxy : public QSortFilterProxyModel {
    Q_OBJECT
  public:
    explicit SceneFilterProxy(QObject* parent = nullptr);
    /// Case-insensitive substring of the name, place, a tag or the notes; empty: all.
    void setSearchText(const QString& text);
    /// A tag the scene must carry; empty: any.
    void setRequiredTag(const QString& tag);
    [[nodiscard]] QString searchText() const { return text_; }
    [[nodiscard]] QString requiredTag() const { return tag_; }

  protected:
    [[nodiscard]] bool filterAcceptsRow(int sourceRow,
                                        const QModelIndex& sourceParent) const override;

  private:
    QString text_;
    QString tag_;
};

}  // namespace srs::widgets
