#include "srs/widgets/scene_library_model.hpp"

#include <QEvent>
#include <QIcon>
#include <QPixmap>
#include <algorithm>

namespace srs::widgets {

SceneLibraryModel::SceneLibraryModel(QObject* parent) : QAbstractTableModel(parent) {}

void SceneLibraryModel::retranslate() {
    if (columnCount() > 0)
        emit headerDataChanged(Qt::Horizontal, 0, columnCount() - 1);
    if (rowCount() > 0 && columnCount() > 0)
        emit dataChanged(index(0, 0), index(rowCount() - 1, columnCount() - 1));
}

bool SceneLibraryModel::event(QEvent* event) {
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    return QAbstractTableModel::event(event);
}

void SceneLibraryModel::setEntries(std::vector<SceneLibraryEntry> entries) {
    beginResetModel();
    entries_ = std::move(entries);
    icons_.clear();
    endResetModel();
}

void SceneLibraryModel::setThumbnailSource(std::function<QImage(std::int64_t)> source) {
    beginResetModel();
    thumbnailSource_ = std::move(source);
    icons_.clear();
    endResetModel();
}

int SceneLibraryModel::rowOf(std::int64_t id) const {
    for (std::size_t r = 0; r < entries_.size(); ++r)
        if (entries_[r].id == id)
            return int(r);
    return -1;
}

QStringList SceneLibraryModel::allTags() const {
    QStringList tags;
    for (const auto& e : entries_)
        tags << e.tags;
    tags.removeDuplicates();
    tags.sort();
    return tags;
}

int SceneLibraryModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : int(entries_.size());
}

int SceneLibraryModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant SceneLibraryModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= int(entries_.size()))
        return {};
    const auto& e = entries_[std::size_t(index.row())];
    if (role == IdRole)
        return QVariant::fromValue<qint64>(e.id);
    if (role == Qt::DecorationRole && index.column() == Name) {
        if (const auto it = icons_.constFind(e.id); it != icons_.constEnd())
            return it->isNull() ? QVariant() : QVariant(*it);
        QImage image = e.thumbnail;
        if (image.isNull() && thumbnailSource_)
            image = thumbnailSource_(e.id);
        const QIcon icon = image.isNull() ? QIcon() : QIcon(QPixmap::fromImage(image));
        icons_.insert(e.id, icon);
        return icon.isNull() ? QVariant() : QVariant(icon);
    }
    if (role == Qt::ToolTipRole)
        return tr("%1\nplace: %2\nframes: %3\n%4")
            .arg(e.name, e.place, e.frames.join(QStringLiteral(", ")), e.notes);
    if (role == SortRole && index.column() == Keypoints)
        return e.keypoints;
    if (role != Qt::DisplayRole && role != SortRole && role != Qt::EditRole)
        return {};
    switch (index.column()) {
        case Name:
            return e.name;
        case Place:
            return e.place;
        case Tags:
            return e.tags.join(QStringLiteral(", "));
        case Keypoints:
            return e.keypoints;
        case Depth:
            return e.hasDepth ? tr("pair") : tr("single frame");
        case Frames:
            return e.frames.join(QStringLiteral(", "));
        case Notes:
            return e.notes;
        case Created:
            return e.created;
        default:
            return {};
    }
}

QVariant SceneLibraryModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    switch (section) {
        case Name:
            return tr("name");
        case Place:
            return tr("place");
        case Tags:
            return tr("tags");
        case Keypoints:
            return tr("N_d");
        case Depth:
            return tr("depth");
        case Frames:
            return tr("frames");
        case Notes:
            return tr("notes");
        case Created:
            return tr("created");
        default:
            return {};
    }
}

SceneFilterProxy::SceneFilterProxy(QObject* parent) : QSortFilterProxyModel(parent) {
    setSortRole(SceneLibraryModel::SortRole);
}

void SceneFilterProxy::setSearchText(const QString& text) {
    text_ = text.trimmed();
    invalidateFilter();
}

void SceneFilterProxy::setRequiredTag(const QString& tag) {
    tag_ = tag;
    invalidateFilter();
}

bool SceneFilterProxy::filterAcceptsRow(int sourceRow, const QModelIndex& sourceParent) const {
    const auto* model = qobject_cast<const SceneLibraryModel*>(sourceModel());
    if (model == nullptr || sourceParent.isValid() || sourceRow >= int(model->entries().size()))
        return true;
    const auto& e = model->entries()[std::size_t(sourceRow)];
    if (!tag_.isEmpty() && !e.tags.contains(tag_))
        return false;
    if (text_.isEmpty())
        return true;
    const auto has = [this](const QString& s) { return s.contains(text_, Qt::CaseInsensitive); };
    return has(e.name) || has(e.place) || has(e.notes) ||
           std::any_of(e.tags.begin(), e.tags.end(), has);
}

}  // namespace srs::widgets
