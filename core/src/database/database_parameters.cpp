#include "srs/database/database_parameters.hpp"

#include "srs/error.hpp"

namespace srs {

namespace {

std::string joined(const std::vector<std::string>& items) {
    std::string out;
    for (const auto& i : items)
        out += (out.empty() ? "" : ", ") + i;
    return out;
}

}  // namespace

std::string profileOfFile(const std::filesystem::path& file) {
    return file.filename().string();
}

DatabaseParameters databaseParameters(const ReferenceDatabase& db,
                                      const std::filesystem::path& overrides) {
    DatabaseParameters out;
    if (const auto stored = db.storedParameters()) {
        try {
            out.parameters = parametersFromJson(
                stored->json, db.path().string() + " (the database's parameters)");
        } catch (const Error& e) {
            throw Error(ErrorKind::Corrupt,
                        std::string(e.what()) +
                            "; the database's stored parameters cannot be read (a damaged row)");
        }
        out.profile = "the database's own (" + stored->profile + ")";
        out.stored = stored->profile;
    } else {
        out.stored = kThesisDefaultsProfile;
        out.profile = std::string(kThesisDefaultsProfile) +
                      " (the database has no parameters "
                      "of its own yet)";
    }
    if (!overrides.empty()) {
        out.parameters = loadParameters(overrides, out.parameters);
        validate(out.parameters);
        requireDatabaseEncoding(db, out.parameters, overrides.string());
        out.profile += ", with " + profileOfFile(overrides) + " over them";
        // a file over the thesis defaults is that file's profile (every file applies over them)
        out.stored = out.stored == kThesisDefaultsProfile
                         ? profileOfFile(overrides)
                         : out.stored + ", with " + profileOfFile(overrides) + " over them";
    }
    return out;
}

void requireDatabaseEncoding(const ReferenceDatabase& db, const Parameters& parameters,
                             const std::string& source) {
    if (db.sceneCount() == 0)
        return;
    const auto stored = db.storedParameters();
    if (!stored || stored->encodingHash == encodingHash(parameters))
        return;
    Parameters own;
    std::string keys;
    try {
        own = parametersFromJson(stored->json, "the database's parameters");
        keys = joined(encodingDifferences(own, parameters));
    } catch (const Error&) {
        keys = "its stored parameters cannot be read";
    }
    throw Error(ErrorKind::BadInput,
                source + " changes how " + db.path().string() + "'s " +
                    std::to_string(db.sceneCount()) + " scenes are encoded (" + keys +
                    "; the database's parameters: " + stored->profile +
                    "): leave those keys out, or build a new database with them (srs db add "
                    "NEW.srsdb ... --params)");
}

void storeDatabaseParameters(ReferenceDatabase& db, const Parameters& parameters,
                             const std::string& profile) {
    db.setStoredParameters({toJson(parameters), encodingHash(parameters), profile, {}});
}

}  // namespace srs
