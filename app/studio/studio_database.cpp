#include "studio_database.hpp"

#include <QFileInfo>

#include "srs/error.hpp"

namespace srs::studio {

int StudioDatabase::indexOf(const QString& name) const {
    for (std::size_t i = 0; i < scenes.size(); ++i)
        if (QString::fromStdString(scenes[i].name) == name || QString::number(scenes[i].id) == name)
            return int(i);
    return -1;
}

Parameters StudioDatabase::parameters(int index) const {
    if (index < 0 || index >= int(parametersJson.size()) || parametersJson[index].empty())
        return {};
    try {
        return parametersFromJson(parametersJson[index], path.toStdString());
    } catch (const Error&) {
        return {};
    }
}

std::shared_ptr<const StudioDatabase> loadStudioDatabase(const QString& path) {
    if (!QFileInfo::exists(path))
        throw Error(ErrorKind::Io, path.toStdString() + ": no such database file");
    auto out = std::make_shared<StudioDatabase>();
    out->path = path;
    const auto db = ReferenceDatabase::open(path.toStdString());
    out->scenes = db.listScenes();
    for (const auto& summary : out->scenes) {
        auto record = db.scene(summary.id);
        QImage thumbnail;
        if (!record.thumbnailPng.empty())
            (void)thumbnail.loadFromData(record.thumbnailPng.data(),
                                         int(record.thumbnailPng.size()), "PNG");
        out->thumbnails.push_back(thumbnail);
        out->parametersJson.push_back(record.parametersJson);
        out->references.push_back({summary.name, summary.place, std::move(record.cell)});
    }
    return out;
}

}  // namespace srs::studio
