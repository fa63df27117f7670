#include "studio_database.hpp"

#include <QFileInfo>
#include <algorithm>
#include <set>

#include "srs/database/calibrated_query.hpp"
#include "srs/error.hpp"

namespace srs::studio {

StudioDatabase::Connection::Connection(const QString& path)
    : db(ReferenceDatabase::open(path.toStdString())) {}

StudioDatabase::StudioDatabase(const QString& p) : path(p) {
    if (!QFileInfo::exists(path))
        throw Error(ErrorKind::Io, path.toStdString() + ": no such database file");
    connection_ = std::make_shared<Connection>(path);
    scenes = connection_->db.listScenes();
    readDatabaseParameters();
}

void StudioDatabase::readDatabaseParameters() {
    const std::lock_guard lock(connection_->mutex);
    try {
        own_ = srs::databaseParameters(connection_->db);
    } catch (const Error& e) {
        own_ = {Parameters{}, std::string(kThesisDefaultsProfile) + " (" + e.what() + ")",
                kThesisDefaultsProfile};
    }
}

StudioDatabase::StudioDatabase(const StudioDatabase& previous,
                               const std::vector<std::int64_t>& changed)
    : path(previous.path), connection_(previous.connection_) {
    const std::set<std::int64_t> ids(changed.begin(), changed.end());
    std::map<std::int64_t, SceneSummary> fresh;  // the changed scenes that exist now
    {
        const std::lock_guard lock(connection_->mutex);
        for (const std::int64_t id : ids)
            if (auto s = connection_->db.sceneSummary(id))
                fresh.emplace(id, std::move(*s));
    }
    // merge in id order: the unchanged summaries as they were, the changed ones read now
    scenes.reserve(previous.scenes.size() + fresh.size());
    auto next = fresh.begin();
    for (const auto& s : previous.scenes) {
        for (; next != fresh.end() && next->first < s.id; ++next)
            scenes.push_back(next->second);
        if (!ids.count(s.id))
            scenes.push_back(s);
    }
    for (; next != fresh.end(); ++next)
        scenes.push_back(next->second);
    readDatabaseParameters();  // a re-encoding of every scene changes them
    const std::lock_guard lock(previous.mutex_);
    for (const auto& [id, image] : previous.thumbnails_)
        if (!ids.count(id))
            thumbnails_.emplace(id, image);
    if (previous.referencesRead_) {
        references_.reserve(scenes.size());
        const std::lock_guard connectionLock(connection_->mutex);
        for (const auto& s : scenes) {
            const int before = ids.count(s.id) ? -1 : previous.indexOfId(s.id);
            references_.push_back(
                before >= 0 ? previous.references_[std::size_t(before)]
                            : ReferenceScene{s.name, s.place, connection_->db.scene(s.id).cell});
        }
        referencesRead_ = true;
    }
}

int StudioDatabase::indexOf(const QString& name) const {
    for (std::size_t i = 0; i < scenes.size(); ++i)
        if (QString::fromStdString(scenes[i].name) == name || QString::number(scenes[i].id) == name)
            return int(i);
    return -1;
}

int StudioDatabase::indexOfId(std::int64_t id) const {
    const auto it =
        std::lower_bound(scenes.begin(), scenes.end(), id,
                         [](const SceneSummary& s, std::int64_t v) { return s.id < v; });
    return it != scenes.end() && it->id == id ? int(it - scenes.begin()) : -1;
}

std::string StudioDatabase::parametersJson(int index) const {
    if (index < 0 || index >= int(scenes.size()))
        return {};
    const std::lock_guard lock(connection_->mutex);
    try {
        return connection_->db.parametersJsonOf(scenes[std::size_t(index)].id);
    } catch (const Error&) {
        return {};
    }
}

Parameters StudioDatabase::parameters(int index) const {
    const std::string json = parametersJson(index);
    if (json.empty())
        return {};
    try {
        return parametersFromJson(json, path.toStdString());
    } catch (const Error&) {
        return {};
    }
}

QImage StudioDatabase::thumbnail(int index) const {
    if (index < 0 || index >= int(scenes.size()))
        return {};
    const std::int64_t id = scenes[std::size_t(index)].id;
    const std::lock_guard lock(mutex_);
    if (const auto it = thumbnails_.find(id); it != thumbnails_.end())
        return it->second;
    QImage image;
    try {
        const std::lock_guard connectionLock(connection_->mutex);
        const auto png = connection_->db.thumbnail(id);
        if (!png.empty())
            (void)image.loadFromData(png.data(), int(png.size()), "PNG");
    } catch (const Error&) {
        // no thumbnail: the view shows none
    }
    thumbnails_[id] = image;
    return image;
}

ReferenceScene StudioDatabase::reference(int index) const {
    const auto& summary = scenes.at(std::size_t(index));
    const std::lock_guard lock(mutex_);
    if (referencesRead_)
        return references_[std::size_t(index)];
    const std::lock_guard connectionLock(connection_->mutex);
    return {summary.name, summary.place, connection_->db.scene(summary.id).cell};
}

const std::vector<ReferenceScene>& StudioDatabase::references() const {
    const std::lock_guard lock(mutex_);
    if (!referencesRead_) {
        std::vector<ReferenceScene> out;
        out.reserve(scenes.size());
        const std::lock_guard connectionLock(connection_->mutex);
        for (const auto& summary : scenes)
            out.push_back({summary.name, summary.place, connection_->db.scene(summary.id).cell});
        references_ = std::move(out);
        referencesRead_ = true;
    }
    return references_;
}

DatabaseQuery StudioDatabase::query(const SceneCell& test, const Parameters& parameters) const {
    const std::lock_guard lock(queryMutex_);
    if (!queryDb_)
        queryDb_ = std::make_unique<ReferenceDatabase>(ReferenceDatabase::open(path.toStdString()));
    if (parameters.decision.calibrated)  // the calibration brought up to date and stored, here
        return queryDatabaseCalibrated(*queryDb_, test, parameters, Variant{}, 0, 0,
                                       SearchMode::Auto, true, path.toStdString())
            .query;
    return queryDatabase(*queryDb_, test, parameters, Variant{}, 0, 0, SearchMode::Auto, true);
}

std::optional<std::vector<int>> StudioDatabase::shortlist(const SceneCell& test,
                                                          const Parameters& parameters) const {
    const auto& sp = parameters.shortlist;
    const std::size_t k = std::size_t(sp.k);
    if (k == 0 || k >= scenes.size() || scenes.size() < std::size_t(sp.exhaustiveBelow))
        return std::nullopt;
    const std::lock_guard lock(queryMutex_);
    try {
        if (!queryDb_)
            queryDb_ =
                std::make_unique<ReferenceDatabase>(ReferenceDatabase::open(path.toStdString()));
        if (!searcher_) {
            if (!queryDb_->shortlistVocabulary())
                (void)buildShortlistIndex(*queryDb_, sp);
            searcher_ = ShortlistSearcher::open(*queryDb_, sp, true);
        }
    } catch (const Error&) {
        return std::nullopt;  // no usable index: every scene is compared
    }
    std::vector<int> out;
    for (const auto& hit : searcher_->search(test, k))
        if (const int index = indexOfId(hit.sceneId); index >= 0)
            out.push_back(index);
    return out;
}

std::optional<std::string> StudioDatabase::holdProblem() const {
    return connection_->db.holdProblem();  // the hold is fixed at opening: no lock needed
}

std::shared_ptr<const StudioDatabase> loadStudioDatabase(const QString& path) {
    return std::make_shared<const StudioDatabase>(path);
}

}  // namespace srs::studio
