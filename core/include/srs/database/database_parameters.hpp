#pragma once
// A database remembers its parameters: every command on a database (query, calibrate,
// add, index, add-distractors, evaluate --distractors, the studio) starts from the
// parameters its scenes are encoded with, and a --params file applies over them (keys it
// leaves out keep the database's value). A file that would encode otherwise than the
// database's scenes is refused, naming the keys: results are never silently mixed.
#include <filesystem>
#include <string>

#include "srs/database/reference_database.hpp"
#include "srs/parameters.hpp"

namespace srs {

/// The parameters a command runs with on a database, and where they came from.
struct DatabaseParameters {
    Parameters parameters;
    /// In words, for reports and explanations: "the database's own (real_photos.json)",
    /// "the database's own (the thesis defaults), with tweak.json over them".
    std::string profile;
    /// The profile to store when these become the database's own (before its first scene):
    /// "real_photos.json", "real_photos.json, with tweak.json over them".
    std::string stored;
};

/// The profile of the thesis defaults, as stored and reported.
inline constexpr const char* kThesisDefaultsProfile = "the thesis defaults";

/// The database's own parameters (the thesis defaults while it has none: a new, empty
/// database), with `overrides` (a --params file; empty: none) read over them. Throws
/// Error(BadInput) naming the file and the keys when the result would encode otherwise
/// than the scenes the database holds, and Error(Corrupt) when its stored parameters
/// cannot be read.
[[nodiscard]] DatabaseParameters databaseParameters(const ReferenceDatabase& db,
                                                    const std::filesystem::path& overrides = {});

/// Refuses `parameters` (from `source`, named in the message) when they would encode
/// otherwise than the scenes `db` holds; a database without scenes takes any.
void requireDatabaseEncoding(const ReferenceDatabase& db, const Parameters& parameters,
                             const std::string& source);

/// Stores `parameters` as the database's own, `profile` saying where they came from
/// (a file's name, kThesisDefaultsProfile). Refused while a scene is encoded otherwise.
void storeDatabaseParameters(ReferenceDatabase& db, const Parameters& parameters,
                             const std::string& profile);

/// The encoding keys that differ between two parameters' JSON (as a scene or a database
/// stores them): "features.working_long_side 640 -> 512, ...", or why that cannot be told.
[[nodiscard]] std::string encodingDifferencesInWords(const std::string& fromJson,
                                                     const std::string& toJson);

/// How a --params file is named in a profile: its file name.
[[nodiscard]] std::string profileOfFile(const std::filesystem::path& file);

}  // namespace srs
