#pragma once
// The reference database D_ref (thesis sec 6.2) as one SQLite file (.srsdb):
// scenes with their source frames, thumbnail, tags, notes, the parameters
// used and the encoded Scene cell. WAL journal; every change is one
// transaction; opening checks integrity and never overwrites a damaged or
// foreign file.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "srs/database/database_hold.hpp"
#include "srs/database/vlad_vocabulary.hpp"
#include "srs/open_database_files.hpp"
#include "srs/scene/scene_cell.hpp"

struct sqlite3;

namespace srs {

inline constexpr int kDatabaseSchemaVersion = 7;

/// What a new reference scene brings.
struct NewScene {
    std::string name;                     ///< unique in the database
    std::string place;                    ///< the place it shows; empty: its name
    std::vector<std::string> framePaths;  ///< f1[, f2]
    std::vector<unsigned char> thumbnailPng;
    std::vector<std::string> tags;
    std::string notes;
    std::string parametersJson;  ///< parameters of the encoding
    SceneCell cell;              ///< the encoded Scene cell (its hash is stored)
    /// Set when a removed scene comes back (undo): it gets this id again when it is
    /// free, and this creation time (ISO 8601). 0 / empty: a new id, now.
    std::int64_t restoreId = 0;
    std::string restoreCreated;
};

/// A scene without its Scene cell (cheap to list).
struct SceneSummary {
    std::int64_t id = 0;
    std::string name;
    std::string place;
    std::string created;  ///< ISO 8601, UTC
    std::vector<std::string> framePaths;
    std::vector<std::string> tags;
    std::string notes;
    std::uint64_t parametersHash = 0;
    std::size_t keypoints = 0;  ///< N_d over H, S, V
    bool hasDepth = true;
};

struct SceneRecord {
    SceneSummary summary;
    std::vector<unsigned char> thumbnailPng;
    std::string parametersJson;
    SceneCell cell;
};

/// The parameters a database's scenes are encoded with (schema 7): the base of every
/// command on the database (database_parameters.hpp).
struct StoredParameters {
    std::string json;                ///< toJson(Parameters) as stored
    std::uint64_t encodingHash = 0;  ///< encodingHash of those parameters
    std::string profile;             ///< where they came from, in words ("real_photos.json")
    std::string made;                ///< when they were set, ISO 8601 UTC
};

/// A scene's new encoding (updateEncodings); the pointers outlive the call.
struct EncodingUpdate {
    std::int64_t id = 0;
    const SceneCell* cell = nullptr;
    const std::string* parametersJson = nullptr;
};

/// One scene's global descriptor for the shortlist index.
struct ShortlistVector {
    std::int64_t sceneId = 0;
    std::vector<float> vector;
};

/// The stored vectors of the current vocabulary, and the scenes that lack one.
struct StoredShortlistVectors {
    std::vector<std::int64_t> ids;  ///< in id order
    std::vector<float> data;        ///< ids.size() x dimension, row-major
    /// Scenes whose vector is missing, made with another vocabulary, or damaged.
    std::vector<std::int64_t> stale;
};

class ReferenceDatabase {
  public:
    /// Creates a new database; throws Error(Io) if the file exists.
    [[nodiscard]] static ReferenceDatabase create(const std::filesystem::path& file);
    /// Opens an existing database: quick_check, application id, schema
    /// version (older schemas are migrated in one transaction; newer ones are
    /// refused). Throws Error(Corrupt) for a damaged or foreign file, which is
    /// left untouched.
    [[nodiscard]] static ReferenceDatabase open(const std::filesystem::path& file);

    ReferenceDatabase(ReferenceDatabase&&) noexcept;
    ReferenceDatabase& operator=(ReferenceDatabase&&) noexcept;
    ~ReferenceDatabase();

    [[nodiscard]] const std::filesystem::path& path() const { return path_; }
    [[nodiscard]] int schemaVersion() const;
    /// nullopt while this connection still holds the database's files as SQLite needs
    /// (database_hold.hpp); else what broke the hold. Every write checks it inside its
    /// transaction and throws Error(HoldLost) instead of writing.
    [[nodiscard]] std::optional<std::string> holdProblem() const;

    /// Adds one scene in one transaction; returns its id. Throws
    /// Error(BadInput) for a duplicate or empty name, and for a scene encoded otherwise
    /// than the database's parameters (naming the keys): a database never mixes
    /// encodings. A database without parameters takes the first scene's.
    std::int64_t addScene(const NewScene& scene);
    /// Adds scenes one transaction each (a kill keeps every scene committed
    /// before it); `progress(done, total)` after each.
    std::vector<std::int64_t> addScenes(
        const std::vector<NewScene>& scenes,
        const std::function<void(std::size_t, std::size_t)>& progress = {});
    void removeScene(std::int64_t id);
    void renameScene(std::int64_t id, const std::string& name);
    void setTags(std::int64_t id, const std::vector<std::string>& tags);
    void setNotes(std::int64_t id, const std::string& notes);
    void setPlace(std::int64_t id, const std::string& place);
    /// Replaces the encoding of a scene (re-encoding with other parameters).
    void updateEncoding(std::int64_t id, const SceneCell& cell, const std::string& parametersJson);
    /// Replaces the encodings of several scenes and then, when given, the database's
    /// parameters, all in one transaction: a re-encoding of the whole database is never
    /// half written. The same check as setStoredParameters.
    void updateEncodings(const std::vector<EncodingUpdate>& updates,
                         const std::optional<StoredParameters>& parameters = std::nullopt);

    /// The database's own parameters (schema 7), nullopt while it has none (a new
    /// database that no command has given any, and no scene).
    [[nodiscard]] std::optional<StoredParameters> storedParameters() const;
    /// Sets them, in one transaction (`made` is now when empty). Refused, Error(BadInput)
    /// naming the keys, while a scene is encoded otherwise: re-encode first.
    void setStoredParameters(const StoredParameters& parameters);

    [[nodiscard]] std::vector<SceneSummary> listScenes() const;
    /// One scene's summary, as listScenes gives it, or nullopt when no scene has the id.
    [[nodiscard]] std::optional<SceneSummary> sceneSummary(std::int64_t id) const;
    [[nodiscard]] std::optional<std::int64_t> findScene(const std::string& name) const;
    [[nodiscard]] SceneRecord scene(std::int64_t id) const;
    [[nodiscard]] std::size_t sceneCount() const;
    /// One scene's thumbnail PNG and the JSON of its encoding's parameters, without
    /// reading its Scene cell (what a library view shows lazily).
    [[nodiscard]] std::vector<unsigned char> thumbnail(std::int64_t id) const;
    [[nodiscard]] std::string parametersJsonOf(std::int64_t id) const;

    /// The stored decision calibration (JSON of decision_calibration.hpp) made with
    /// `parametersHash` (calibrationHash), if any.
    [[nodiscard]] std::optional<std::string> calibration(std::uint64_t parametersHash) const;
    /// Stores or replaces it, in one transaction.
    void storeCalibration(std::uint64_t parametersHash, const std::string& json);

    // The shortlist index (shortlist.hpp). Once a vocabulary is stored, addScene and
    // updateEncoding store the scene's vector in their own transaction.

    /// The stored vocabulary, if any; throws Error(Corrupt) when it is damaged or foreign.
    [[nodiscard]] std::optional<VladVocabulary> shortlistVocabulary() const;
    /// When and on how many scenes the vocabulary was made ("2026-12-17T20:00:00Z, trained on
    /// 1000 scenes").
    [[nodiscard]] std::optional<std::string> shortlistVocabularyMade() const;
    /// Replaces the vocabulary and every vector, in one transaction (a rebuild).
    void storeShortlistIndex(const VladVocabulary& vocabulary, std::size_t trainedOn,
                             const std::vector<ShortlistVector>& vectors);
    /// Stores vectors made with the stored vocabulary of `vocabularyHash`, in one
    /// transaction (refused if the vocabulary changed meanwhile); removed scenes are skipped.
    void storeShortlistVectors(std::uint64_t vocabularyHash,
                               const std::vector<ShortlistVector>& vectors);
    /// The vectors of `vocabulary` and the scenes that need a new one.
    [[nodiscard]] StoredShortlistVectors shortlistVectors(const VladVocabulary& vocabulary) const;
    /// Removes the index (the database is then searched exhaustively).
    void dropShortlistIndex();

  private:
    ReferenceDatabase(std::filesystem::path path, sqlite3* db);
    /// The stored vocabulary (cached while its hash is unchanged), or null.
    [[nodiscard]] const VladVocabulary* currentVocabulary() const;
    /// Inside a write transaction: the scene's vector, when a vocabulary exists.
    void updateShortlistVector(std::int64_t id, const SceneCell& cell);
    /// One transaction: `sql` (UPDATE ... SET column = ? WHERE id = ?) with `value`; the scene must
    /// exist.
    void updateText(std::int64_t id, const char* sql, const std::string& value);
    struct Closer {
        void operator()(sqlite3* db) const;
    };
    /// Opens the hold once the connection has read the file (open, create).
    void takeHold();
    std::filesystem::path path_;
    std::unique_ptr<OpenDatabaseFile> registration_;  ///< outlives db_ (destroyed after it)
    std::unique_ptr<DatabaseHold> hold_;
    std::unique_ptr<sqlite3, Closer> db_;
    mutable std::shared_ptr<const VladVocabulary> vocabulary_;
};

}  // namespace srs
