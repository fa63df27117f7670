#pragma once
// An open reference database as the studio's views share it. Opening reads the
// scene summaries only; thumbnails, parameters and Scene cells are read when a
// view first asks for them (docs/scale.md: 10,000 scenes open in about a second).
// Every accessor is safe to call from workers: the lazy parts are guarded.
#include <QImage>
#include <QString>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "srs/database/database_parameters.hpp"
#include "srs/database/reference_database.hpp"
#include "srs/database/shortlist.hpp"
#include "srs/parameters.hpp"
#include "srs/scene/scene_query.hpp"

namespace srs::studio {

class StudioDatabase {
  public:
    /// Opens a database and reads its summaries; throws srs::Error naming the file
    /// (missing, damaged, foreign).
    explicit StudioDatabase(const QString& path);
    /// `previous` after an edit of the scenes `changed` (edited, removed or added since
    /// it was read): only their rows are read again. The other summaries, the cached
    /// thumbnails and Scene cells are kept, and the connection is shared, so an edit at
    /// 10,000 scenes costs the changed rows, not a reopen and a listing. Equal to a
    /// fresh StudioDatabase(path) when nothing else wrote to the file meanwhile.
    StudioDatabase(const StudioDatabase& previous, const std::vector<std::int64_t>& changed);

    QString path;
    std::vector<SceneSummary> scenes;

    /// nullopt while the studio still holds the database's files (database_hold.hpp);
    /// else what broke the hold. Cheap: file metadata only.
    [[nodiscard]] std::optional<std::string> holdProblem() const;

    [[nodiscard]] int indexOf(const QString& name) const;
    /// The index of scene `id`, or -1 (a binary search: scenes are in id order).
    [[nodiscard]] int indexOfId(std::int64_t id) const;
    /// The database's own parameters (database_parameters.hpp), as every query, stepping,
    /// import and calibration of the studio uses them, and srs query without --params: read
    /// when the database is opened or edited (the defaults, so named, when unreadable).
    [[nodiscard]] const DatabaseParameters& databaseParameters() const { return own_; }
    /// The parameters of scene `index`'s encoding (the defaults when unreadable).
    [[nodiscard]] Parameters parameters(int index) const;
    /// Their JSON as stored (empty when unreadable).
    [[nodiscard]] std::string parametersJson(int index) const;
    /// The scene's thumbnail (null when it has none or it cannot be read), cached.
    [[nodiscard]] QImage thumbnail(int index) const;
    /// Scene `index` as a query reference (its cell read now unless references() was).
    /// Throws srs::Error(Corrupt) naming the scene for a damaged cell.
    [[nodiscard]] ReferenceScene reference(int index) const;
    /// Every scene as a query reference, read on the first call (seconds for a large
    /// database: call it from a worker). Throws srs::Error naming a damaged scene.
    [[nodiscard]] const std::vector<ReferenceScene>& references() const;
    /// A test against the database as srs query does it: every reference, or the
    /// shortlist's K from shortlist.exhaustive_below scenes on (docs/scale.md), on a
    /// connection of its own (the views' reads are not held up). With decision.calibrated,
    /// every reference, at the floors of the database's calibration, brought up to date
    /// and stored (queryDatabaseCalibrated). Call it from a worker.
    [[nodiscard]] DatabaseQuery query(const SceneCell& test, const Parameters& parameters) const;
    /// The scenes (indices into `scenes`) the shortlist ranks first for `test`, when
    /// the database is large enough for one (shortlist.exhaustive_below, shortlist.k);
    /// nullopt: compare with every scene. Builds the index if it is missing.
    [[nodiscard]] std::optional<std::vector<int>> shortlist(const SceneCell& test,
                                                            const Parameters& parameters) const;

  private:
    void readDatabaseParameters();
    /// The reading connection, shared with the databases made from this one.
    struct Connection {
        explicit Connection(const QString& path);
        std::mutex mutex;  ///< guards db's use
        ReferenceDatabase db;
    };
    std::shared_ptr<Connection> connection_;
    DatabaseParameters own_;
    mutable std::mutex mutex_;  ///< guards the caches (taken before connection_->mutex)
    mutable std::map<std::int64_t, QImage> thumbnails_;  ///< by scene id
    mutable std::vector<ReferenceScene> references_;
    mutable bool referencesRead_ = false;
    mutable std::mutex queryMutex_;  ///< guards queryDb_
    mutable std::unique_ptr<ReferenceDatabase> queryDb_;
    mutable std::optional<ShortlistSearcher> searcher_;  ///< opened by shortlist()
};

/// Opens a database (StudioDatabase's constructor).
[[nodiscard]] std::shared_ptr<const StudioDatabase> loadStudioDatabase(const QString& path);

}  // namespace srs::studio
