#include "curation_session.hpp"

#include <QStringList>
#include <algorithm>

#include "srs/database/database_parameters.hpp"
#include "srs/database/scene_import.hpp"
#include "srs/error.hpp"

namespace srs::studio {

CurationSession::CurationSession(const QString& path, QObject* parent)
    : CurationSession(path, ReferenceDatabase::open(path.toStdString()), parent) {}

CurationSession::CurationSession(const QString& path, ReferenceDatabase database, QObject* parent)
    : QObject(parent), path_(path), database_(std::move(database)) {
    undo_.setUndoLimit(200);
}

std::unique_ptr<CurationSession> CurationSession::create(const QString& path) {
    auto database = ReferenceDatabase::create(path.toStdString());
    // a new database's own parameters: the studio encodes its imports with them
    storeDatabaseParameters(database, Parameters{}, kThesisDefaultsProfile);
    return std::unique_ptr<CurationSession>(
        new CurationSession(path, std::move(database), nullptr));
}

CurationSession::Handle CurationSession::handle(std::int64_t id) {
    auto& h = handles_[id];
    if (!h)
        h = std::make_shared<std::int64_t>(id);
    return h;
}

std::vector<std::int64_t> CurationSession::takeTouched() {
    std::vector<std::int64_t> out(touched_.begin(), touched_.end());
    touched_.clear();
    return out;
}

void CurationSession::setField(const Handle& scene, SceneField field, const std::string& value) {
    touched_.insert(*scene);
    switch (field) {
        case SceneField::Name:
            database_.renameScene(*scene, value);
            break;
        case SceneField::Place:
            database_.setPlace(*scene, value);
            break;
        case SceneField::Notes:
            database_.setNotes(*scene, value);
            break;
        case SceneField::Tags:
            database_.setTags(*scene, splitTags(QString::fromStdString(value)));
            break;
    }
}

std::string CurationSession::field(const Handle& scene, SceneField field) const {
    const auto s = database_.sceneSummary(*scene);
    if (!s)
        throw Error(ErrorKind::BadInput,
                    path_.toStdString() + ": no scene with id " + std::to_string(*scene));
    switch (field) {
        case SceneField::Name:
            return s->name;
        case SceneField::Place:
            return s->place;
        case SceneField::Notes:
            return s->notes;
        case SceneField::Tags:
            return joinTags(s->tags).toStdString();
    }
    return {};
}

std::vector<NewScene> CurationSession::remove(const std::vector<Handle>& scenes) {
    std::vector<NewScene> removed;
    std::vector<Handle> done;
    try {
        for (const auto& h : scenes) {
            NewScene scene = newSceneOf(database_.scene(*h));
            touched_.insert(*h);
            database_.removeScene(*h);
            handles_.erase(*h);
            removed.push_back(std::move(scene));
            done.push_back(h);
        }
    } catch (...) {
        add(done, removed);  // all or nothing: put back what went
        throw;
    }
    return removed;
}

void CurationSession::add(const std::vector<Handle>& handles, const std::vector<NewScene>& scenes) {
    std::vector<Handle> done;
    try {
        for (std::size_t i = 0; i < scenes.size(); ++i) {
            const std::int64_t id = database_.addScene(scenes[i]);
            touched_.insert(id);
            *handles[i] = id;
            handles_[id] = handles[i];
            done.push_back(handles[i]);
        }
    } catch (...) {
        for (const auto& h : done) {  // all or nothing: take out what came
            touched_.insert(*h);
            database_.removeScene(*h);
            handles_.erase(*h);
        }
        throw;
    }
}

void CurationSession::updateEncodings(const std::vector<EncodingUpdate>& updates,
                                      const std::optional<StoredParameters>& parameters) {
    for (const auto& u : updates)
        touched_.insert(u.id);
    database_.updateEncodings(updates, parameters);
}

std::vector<std::string> splitTags(const QString& text) {
    std::vector<std::string> tags;
    for (const QString& t : text.split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        const std::string tag = t.trimmed().toStdString();
        if (!tag.empty() && std::find(tags.begin(), tags.end(), tag) == tags.end())
            tags.push_back(tag);
    }
    return tags;
}

QString joinTags(const std::vector<std::string>& tags) {
    QStringList out;
    for (const auto& t : tags)
        out << QString::fromStdString(t);
    return out.join(QStringLiteral(", "));
}

}  // namespace srs::studio
