#include "srs/database/database_parameters.hpp"

#include "srs/error.hpp"

namespace srs {

namespace {

/// requireDatabaseEncoding with the database's parameters read already.
void refuseEncodingChange(const ReferenceDatabase& db,
                          const std::optional<StoredParameters>& stored,
                          const Parameters& parameters, const std::string& source) {
    if (!stored || stored->encodingHash == encodingHash(parameters))
        return;
    const std::size_t scenes = db.sceneCount();
    if (scenes == 0)
        return;
    throw Error(ErrorKind::BadInput,
                source + " changes how " + db.path().string() + "'s " + std::to_string(scenes) +
                    " scenes are encoded (" +
                    encodingDifferencesInWords(stored->json, toJson(parameters)) +
                    "; the database's parameters: " + stored->profile +
                    "): leave those keys out, or build a new database with them (srs db add "
                    "NEW.srsdb ... --params)");
}

}  // namespace

std::string encodingDifferencesInWords(const std::string& fromJson, const std::string& toJson) {
    try {
        std::string out;
        for (const auto& k : encodingDifferences(parametersFromJson(fromJson, "stored"),
                                                 parametersFromJson(toJson, "new")))
            out += (out.empty() ? "" : ", ") + k;
        return out.empty() ? "keys that hash alike but differ" : out;
    } catch (const Error&) {
        return "parameters that cannot be read";
    }
}

std::string profileOfFile(const std::filesystem::path& file) {
    return file.filename().string();
}

DatabaseParameters databaseParameters(const ReferenceDatabase& db,
                                      const std::filesystem::path& overrides) {
    DatabaseParameters out;
    const auto stored = db.storedParameters();
    if (stored) {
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
        refuseEncodingChange(db, stored, out.parameters, overrides.string());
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
    refuseEncodingChange(db, db.storedParameters(), parameters, source);
}

void storeDatabaseParameters(ReferenceDatabase& db, const Parameters& parameters,
                             const std::string& profile) {
    db.setStoredParameters({toJson(parameters), encodingHash(parameters), profile, {}});
}

}  // namespace srs
