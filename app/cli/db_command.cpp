// srs db create|add|list|show|remove|rename|tag|calibrate|index|add-distractors|export|
// check|recover: the reference database.
#include <algorithm>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "cli_common.hpp"
#include "command_registry.hpp"
#include "srs/database/database_parameters.hpp"
#include "srs/database/database_recovery.hpp"
#include "srs/database/distractors.hpp"
#include "srs/database/reference_database.hpp"
#include "srs/database/scene_import.hpp"
#include "srs/database/shortlist.hpp"
#include "srs/error.hpp"
#include "srs/evaluation/manifest.hpp"
#include "srs/features/surf.hpp"
#include "srs/file_system.hpp"
#include "srs/image/image_io.hpp"
#include "srs/parallel_for.hpp"
#include "srs/scene/decision_calibration.hpp"
#include "srs/scene/scene_cell_file.hpp"
#include "srs/session/import_review.hpp"

namespace srs::cli {
namespace {

struct DbOptions {
    std::string db, params, manifest, name, place, target, newName, dir;
    std::vector<std::string> frames, tags, from;
    JsonOption json;           ///< srs db list
    JsonOption calibrateJson;  ///< srs db calibrate
    bool review = false;
    bool skipMatching = false;
    bool rebuild = false;
    bool drop = false;
    std::size_t count = 0;
    std::uint64_t seed = 0;
    int threads = 0;
};

/// Before the first scenes of a database: the parameters they will be encoded with become
/// the database's own (database_parameters.hpp), under the profile they came from.
void keepParametersOfFirstScenes(ReferenceDatabase& db, const DatabaseParameters& inUse) {
    if (db.sceneCount() == 0)
        storeDatabaseParameters(db, inUse.parameters, inUse.stored);
}

/// srs db index: build, rebuild or drop the shortlist index, or say what it holds.
void index(const DbOptions& o) {
    auto db = ReferenceDatabase::open(o.db);
    const Parameters parameters = databaseParameters(db, o.params).parameters;
    if (o.drop) {
        db.dropShortlistIndex();
        std::cout << "dropped the shortlist index of " << o.db << '\n';
        return;
    }
    std::optional<VladVocabulary> vocabulary;
    std::string damage;
    try {
        vocabulary = db.shortlistVocabulary();
    } catch (const Error& e) {
        if (e.kind() != ErrorKind::Corrupt)
            throw;
        damage = e.what();
    }
    if (o.rebuild || !vocabulary) {
        if (!damage.empty())
            std::cerr << "srs db index: " << damage << "; rebuilding it\n";
        ProgressLine progress("srs db index: describing", db.sceneCount());
        const auto report =
            buildShortlistIndex(db, parameters.shortlist, o.threads,
                                [&](std::size_t d, std::size_t) { progress.update(d); });
        for (const auto& s : report.skipped)
            std::cerr << "srs db index: warning: " << s << '\n';
        std::cout << "shortlist index of " << o.db << ": " << report.scenes
                  << " scenes, vocabulary of " << parameters.shortlist.vocabularySize
                  << " words trained on " << report.descriptors << " descriptors of "
                  << report.trainedOn << " scenes (" << static_cast<int>(report.milliseconds)
                  << " ms)\n";
        return;
    }
    std::vector<std::string> notes;
    const auto searcher =
        ShortlistSearcher::open(db, parameters.shortlist, true, o.threads, &notes);
    for (const auto& n : notes)
        std::cerr << "srs db index: " << n << '\n';
    std::cout << "shortlist index of " << o.db << ": " << searcher.index().size()
              << " scenes, vocabulary of " << searcher.vocabulary().words() << " words (hash "
              << hexOf(searcher.vocabulary().hash()) << "; "
              << db.shortlistVocabularyMade().value_or("") << "), "
              << searcher.index().memoryBytes() / 1024 << " KiB resident\n";
}

/// srs db add-distractors: N distractor scenes (distractors.hpp), resumable by name.
void addDistractors(const DbOptions& o) {
    auto db = ReferenceDatabase::open(o.db);
    const DatabaseParameters inUse = databaseParameters(db, o.params);
    Parameters parameters = inUse.parameters;
    parameters.features.threads = 1;  // one scene per worker
    keepParametersOfFirstScenes(db, inUse);
    const auto sources =
        readDistractorSources({o.from.begin(), o.from.end()}, ImageLimits::from(parameters.image));
    for (const auto& s : sources.skipped)
        std::cerr << "srs db add-distractors: warning: " << s << '\n';
    std::vector<std::size_t> todo;
    for (std::size_t i = 0; i < o.count; ++i)
        if (!db.findScene(distractorName(o.seed, i)))
            todo.push_back(i);
    ProgressLine progress("srs db add-distractors: encoding", todo.size());
    const int workers = resolveThreadCount(o.threads);
    const std::size_t batch = static_cast<std::size_t>(workers) * 4;
    std::size_t done = 0;
    for (std::size_t start = 0; start < todo.size(); start += batch) {
        const std::size_t n = std::min(batch, todo.size() - start);
        std::vector<NewScene> scenes(n);
        detail::parallelFor(n, workers, [&](std::size_t j) {
            const EncodedDistractor d =
                encodeDistractor(sources, o.seed, todo[start + j], parameters);
            scenes[j] = newSceneOf(d.reference.id, d.reference.place, d.capture, d.reference.cell,
                                   {"distractor"}, parameters);
            scenes[j].notes = d.notes;
        });
        for (const auto& s : scenes) {  // one transaction each: a kill keeps every one before
            db.addScene(s);
            progress.update(++done);
        }
    }
    std::cout << "added " << todo.size() << " distractors (" << o.count - todo.size()
              << " there already) from " << sources.images.size() << " images -> " << o.db << " ("
              << db.sceneCount() << " scenes)\n";
}

std::int64_t sceneId(const ReferenceDatabase& db, const std::string& nameOrId) {
    if (const auto id = db.findScene(nameOrId))
        return *id;
    try {
        std::size_t used = 0;
        const auto id = std::stoll(nameOrId, &used);
        if (used == nameOrId.size()) {
            (void)db.scene(id);
            return id;
        }
    } catch (const std::logic_error&) {
    }
    throwBadInput(db.path().string() + ": no scene named or numbered \"" + nameOrId + "\"");
}

nlohmann::ordered_json summaryJson(const SceneSummary& s) {
    return {{"id", s.id},
            {"name", s.name},
            {"place", s.place},
            {"created", s.created},
            {"frames", s.framePaths},
            {"tags", s.tags},
            {"notes", s.notes},
            {"keypoints", s.keypoints},
            {"has_depth", s.hasDepth},
            {"parameters_hash", hexOf(s.parametersHash)}};
}

/// srs db add --review: each new scene is examined against the database and the scenes of
/// this import before it (the studio's import review, srs/session/import_review.hpp) and
/// its verdict printed; --skip-matching leaves out the scenes that match. Nothing is added
/// when a scene cannot be encoded.
void addReviewed(ReferenceDatabase& db, const DbOptions& o, const std::vector<ImportItem>& items,
                 const Parameters& parameters) {
    const DatabaseImportReferences references(db);
    ProgressLine progress("srs db add: examining", items.size());
    auto candidates =
        ImportExaminer(&references, parameters).run(items, [&](int done, int, const std::string&) {
            progress.update(std::size_t(done));
            return true;
        });
    for (const auto& c : candidates)
        if (!c.error.empty())
            throwBadInput("srs db add: nothing added; " + c.error);
    std::size_t leftOut = 0;
    for (auto& c : candidates) {
        c.add = !(c.matchesExisting && o.skipMatching);
        leftOut += c.add ? 0 : 1;
        std::cout << "review: " << c.name << ": " << c.verdict()
                  << (c.add ? " -> added" : " -> left out (--skip-matching)") << '\n';
    }
    const auto ids = ImportCommitter(db.path()).run(candidates);
    std::cout << "added " << ids.size() << ", left out " << leftOut << " (parameters "
              << encodingHashHex(parameters) << ") -> " << o.db << '\n';
}

void add(const DbOptions& o) {
    auto db = ReferenceDatabase::open(o.db);
    if (o.skipMatching && !o.review)
        throwBadInput("srs db add: --skip-matching needs --review");
    DatabaseParameters inUse = databaseParameters(db, o.params);
    const Parameters& given = inUse.parameters;
    if (!o.manifest.empty()) {
        const auto manifest = readRecognitionManifest(o.manifest);
        // the manifest's own "parameters" apply over --params, as in srs evaluate
        const Parameters parameters = encodingParametersOf(manifest, given);
        const std::string hash = encodingHashHex(parameters);
        if (!manifest.parametersJson.empty()) {
            std::cerr << "srs db add: " << o.manifest
                      << " sets parameters of its own; they apply over " << inUse.profile << '\n';
            requireDatabaseEncoding(db, parameters, o.manifest + "'s parameters");
            inUse.parameters = parameters;
            inUse.stored += ", with " + profileOfFile(o.manifest) + "'s parameters over them";
        }
        keepParametersOfFirstScenes(db, inUse);
        ProgressLine progress(
            std::string(o.review ? "srs db add: reading " : "srs db add: encoding ") +
                manifest.name,
            manifest.references.size());
        std::size_t added = 0, reused = 0, reencoded = 0, done = 0;
        std::vector<ImportItem> fresh;  // --review: the references not in the database yet
        for (const auto& r : manifest.references) {
            std::vector<std::filesystem::path> frames(r.frames.begin(), r.frames.end());
            if (const auto id = db.findScene(r.id)) {
                if (db.scene(*id).summary.parametersHash == encodingHash(parameters)) {
                    ++reused;  // cached: same encoding parameters
                } else {
                    auto s = encodeNewScene(r.id, r.place, frames, o.tags, parameters);
                    db.updateEncoding(*id, s.cell, s.parametersJson);
                    ++reencoded;
                }
            } else if (o.review) {
                fresh.push_back({r.id, r.place, frames, o.tags});
            } else {
                db.addScene(encodeNewScene(r.id, r.place, frames, o.tags, parameters));
                ++added;
            }
            progress.update(++done);
        }
        if (o.review) {
            if (reused + reencoded > 0)
                std::cout << "re-encoded " << reencoded << ", unchanged " << reused
                          << " (already in the database: not reviewed)\n";
            addReviewed(db, o, fresh, parameters);
            return;
        }
        std::cout << "added " << added << ", re-encoded " << reencoded << ", unchanged " << reused
                  << " (parameters " << hash << ") -> " << o.db << '\n';
        return;
    }
    if (o.frames.empty() || o.frames.size() > 2)
        throwBadInput("srs db add: give one or two frames, or --manifest");
    std::vector<std::filesystem::path> frames(o.frames.begin(), o.frames.end());
    // the name defaults to f1's base name, as in the studio's import
    const std::string name = o.name.empty() ? frames[0].stem().string() : o.name;
    if (name.empty())
        throwBadInput("srs db add: give --name (f1 has no base name)");
    if (o.review) {
        if (db.findScene(name))
            throwBadInput(o.db + ": a scene named \"" + name + "\" exists (give another --name)");
        keepParametersOfFirstScenes(db, inUse);
        addReviewed(db, o, {{name, o.place, frames, o.tags}}, given);
        return;
    }
    keepParametersOfFirstScenes(db, inUse);
    const auto id = db.addScene(encodeNewScene(name, o.place, frames, o.tags, given));
    const auto s = db.scene(id).summary;
    std::cout << "added scene " << id << " \"" << s.name << "\": " << s.keypoints << " keypoints"
              << (s.hasDepth ? "" : " (single frame: no depth)") << '\n';
}

void list(const DbOptions& o) {
    const auto db = ReferenceDatabase::open(o.db);
    const auto scenes = db.listScenes();
    if (o.json.given()) {
        nlohmann::ordered_json j = nlohmann::ordered_json::array();
        for (const auto& s : scenes)
            j.push_back(summaryJson(s));
        emitJson(j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace),
                 o.json.file, std::cout);
        if (o.json.toStdout())
            return;
    }
    std::cout << scenes.size() << " scene" << (scenes.size() == 1 ? "" : "s") << " in " << o.db
              << '\n';
    for (const auto& s : scenes) {
        std::cout << "  " << s.id << "  " << s.name;
        if (s.place != s.name)
            std::cout << "  [place " << s.place << "]";
        std::cout << "  " << s.keypoints << " keypoints" << (s.hasDepth ? "" : ", no depth");
        if (!s.tags.empty()) {
            std::cout << "  tags:";
            for (const auto& t : s.tags)
                std::cout << ' ' << t;
        }
        std::cout << '\n';
    }
}

void show(const DbOptions& o) {
    const auto db = ReferenceDatabase::open(o.db);
    const auto r = db.scene(sceneId(db, o.target));
    auto j = summaryJson(r.summary);
    nlohmann::ordered_json channels;
    const char* names[3] = {"H", "S", "V"};
    for (int c = 0; c < 3; ++c)
        channels[names[c]] = r.cell.channels[static_cast<std::size_t>(c)].size();
    j["channels"] = channels;
    j["frame_size"] = {r.cell.frameSize.width, r.cell.frameSize.height};
    j["warnings"] = r.cell.warnings;
    // a tampered parameters column is shown as such, not thrown as a parse error
    auto parameters = nlohmann::ordered_json::parse(
        r.parametersJson.empty() ? "{}" : r.parametersJson, nullptr, false);
    if (parameters.is_discarded()) {
        j["parameters"] = nullptr;
        j["parameters_error"] = "the stored parameters are not JSON (a damaged row)";
    } else {
        j["parameters"] = parameters;
    }
    std::cout << j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) << '\n';
}

/// srs db calibrate: the decision's floors from the database's cross-place comparisons, and
/// (decision.calibration_synthetic_views) synthetic same-place views of its references.
void calibrate(const DbOptions& o) {
    auto d = ReferenceDatabase::open(o.db);
    const Parameters parameters = databaseParameters(d, o.params).parameters;
    const auto references = loadReferences(d);
    std::vector<std::string> notes;
    std::optional<ProgressLine> line;  // the new comparisons, then the new synthetic views
    const auto comparisons = [&line](std::size_t done, std::size_t total) {
        if (!line)
            line.emplace("srs db calibrate: comparisons", total);
        line->update(done);
    };
    bool views = false;
    const auto progress = [&line, &views](std::size_t done, std::size_t total) {
        if (!views) {
            views = true;
            line.reset();
            line.emplace("srs db calibrate: synthetic same-place views", total);
        }
        line->update(done);
    };
    DecisionCalibration calibration = databaseCalibration(d, references, parameters, true, 0,
                                                          &notes, true, progress, comparisons);
    line.reset();
    const CalibratedDecision decision =
        calibratedDecision(parameters.decision, std::move(calibration));
    const DecisionCalibration& c = decision.calibration;
    for (const auto& n : notes)
        std::cerr << "srs db calibrate: " << n << '\n';
    if (o.calibrateJson.given()) {
        emitJson(nlohmann::ordered_json::parse(calibrationToJson(c))
                     .dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace),
                 o.calibrateJson.file, std::cout);
        if (o.calibrateJson.toStdout())
            return;
    }
    std::cout << c.comparisons.size() << " comparisons (" << c.crossPlace << " cross-place, "
              << c.samePlace << " same-place, " << c.synthetic << " with synthetic views; "
              << c.reused << " reused)\n";
    for (const auto& n : decision.notes)  // as the query with these parameters says them
        std::cout << n << '\n';
}

/// srs db params: the database's own parameters, or --set over them.
void showOrSetParameters(const DbOptions& o) {
    auto db = ReferenceDatabase::open(o.db);
    if (!o.params.empty()) {
        const DatabaseParameters inUse = databaseParameters(db, o.params);
        storeDatabaseParameters(db, inUse.parameters, inUse.stored);
    }
    const auto stored = db.storedParameters();
    if (!stored) {
        std::cout << o.db << ": no parameters of its own yet (commands on it use "
                  << kThesisDefaultsProfile << ")\n";
        return;
    }
    std::cout << o.db << ": " << stored->profile << " (set " << stored->made << "; encoding hash "
              << hexOf(stored->encodingHash) << ")\n"
              << toJson(databaseParameters(db).parameters) << '\n';
}

/// srs db export: every Scene cell as .srsc and scenes.json.
void exportScenes(const DbOptions& o) {
    const auto d = ReferenceDatabase::open(o.db);
    makeOutputFolder(o.dir);
    nlohmann::ordered_json all = nlohmann::ordered_json::array();
    for (const auto& s : d.listScenes()) {
        const auto r = d.scene(s.id);
        const std::string file = std::to_string(s.id) + ".srsc";
        writeSceneCell(std::filesystem::path(o.dir) / file, r.cell);
        auto j = summaryJson(s);
        j["cell"] = file;
        all.push_back(j);
    }
    writeTextFile(std::filesystem::path(o.dir) / "scenes.json",
                  all.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n");
    std::cout << "exported " << all.size() << " scenes to " << o.dir << '\n';
}

/// The db argument every subcommand takes.
void dbArgument(CLI::App* sub, const std::shared_ptr<DbOptions>& o) {
    sub->add_option("db", o->db, "the .srsdb file")->required();
}

/// create, add, list, show, remove, rename, tag: the scenes.
void setupDbScenes(CLI::App* db, const std::shared_ptr<DbOptions>& o) {
    const auto dbArg = [&](CLI::App* sub) { dbArgument(sub, o); };

    auto* create = db->add_subcommand("create", "Create an empty database (never overwrites).");
    dbArg(create);
    create->add_option("--params", o->params,
                       "parameters JSON: the database's own, which every command on it starts "
                       "from (default: the thesis defaults)");
    create->callback([o] {
        const Parameters parameters = parametersFromOption(o->params);
        auto d = ReferenceDatabase::create(o->db);
        storeDatabaseParameters(
            d, parameters, o->params.empty() ? kThesisDefaultsProfile : profileOfFile(o->params));
        std::cout << "created " << o->db
                  << " (parameters: " << d.storedParameters().value_or(StoredParameters{}).profile
                  << ")\n";
    });

    auto* addCmd = db->add_subcommand("add",
                                      "Encode and add one scene (one or two frames), or every "
                                      "reference of a manifest (cached by parameters hash).");
    dbArg(addCmd);
    addCmd->add_option("frames", o->frames, "f1 [f2]");
    addCmd->add_option("--name", o->name, "scene name (unique; default: f1's base name)");
    addCmd->add_option("--place", o->place, "the place it shows (default: its name)");
    // one tag per --tag, so that `--tag a img.jpg` never takes the image for a tag
    addCmd->add_option("--tag", o->tags, "a tag (repeat --tag for several)")
        ->expected(1)
        ->allow_extra_args(false)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    addCmd->add_option("--manifest", o->manifest, "add every reference of a recognition manifest");
    addCmd->add_option("--params", o->params,
                       "parameters JSON, over the database's own (into a database with scenes it "
                       "may not change the encoding)");
    addCmd->add_flag("--review", o->review,
                     "print, for each new scene, whether the SRS matches it to a scene of the "
                     "database or to an earlier scene of this import (the studio's import review)");
    addCmd->add_flag("--skip-matching", o->skipMatching,
                     "with --review: leave out the scenes that match");
    addCmd->callback([o] { add(*o); });

    auto* listCmd = db->add_subcommand("list", "List the scenes.");
    dbArg(listCmd);
    addJsonOption(listCmd, o->json, "the scenes");
    listCmd->callback([o] { list(*o); });

    auto* showCmd = db->add_subcommand("show", "Show one scene (name or id) as JSON.");
    dbArg(showCmd);
    showCmd->add_option("scene", o->target, "name or id")->required();
    showCmd->callback([o] { show(*o); });

    auto* removeCmd = db->add_subcommand("remove", "Remove a scene.");
    dbArg(removeCmd);
    removeCmd->add_option("scene", o->target, "name or id")->required();
    removeCmd->callback([o] {
        auto d = ReferenceDatabase::open(o->db);
        d.removeScene(sceneId(d, o->target));
        std::cout << "removed " << o->target << '\n';
    });

    auto* renameCmd = db->add_subcommand("rename", "Rename a scene.");
    dbArg(renameCmd);
    renameCmd->add_option("scene", o->target, "name or id")->required();
    renameCmd->add_option("new_name", o->newName, "new name")->required();
    renameCmd->callback([o] {
        auto d = ReferenceDatabase::open(o->db);
        d.renameScene(sceneId(d, o->target), o->newName);
        std::cout << "renamed " << o->target << " to " << o->newName << '\n';
    });

    auto* tagCmd = db->add_subcommand("tag", "Set the tags of a scene (none: clear them).");
    dbArg(tagCmd);
    tagCmd->add_option("scene", o->target, "name or id")->required();
    tagCmd->add_option("tags", o->tags, "tags");
    tagCmd->callback([o] {
        auto d = ReferenceDatabase::open(o->db);
        d.setTags(sceneId(d, o->target), o->tags);
        std::cout << "tagged " << o->target << '\n';
    });
}

/// "scene 7 (\"box\"): why" for each.
void printUnreadable(const std::vector<UnreadableScene>& scenes, std::ostream& out) {
    for (const auto& s : scenes)
        out << "  scene " << s.id << (s.name.empty() ? "" : " (\"" + s.name + "\")") << ": "
            << s.why << '\n';
}

/// srs db check: what is damaged; exit 0 only when nothing is.
void check(const DbOptions& o) {
    const DatabaseCheck c = checkDatabase(o.db);
    if (!c.unreadable.empty())
        throw Error(ErrorKind::Corrupt, o.db + ": " + c.unreadable);
    if (c.whole) {
        std::cout << o.db << ": whole (integrity_check ok; all " << c.scenes
                  << " scenes read back whole)\n";
        return;
    }
    std::cout << o.db << ": damaged\n";
    for (const auto& row : c.integrity)
        std::cout << "  integrity_check: " << row << '\n';
    std::cout << "  " << c.scenes - c.damagedScenes.size() << " of " << c.scenes
              << " scenes read back whole; " << c.damagedScenes.size() << " cannot:\n";
    printUnreadable(c.damagedScenes, std::cout);
    throw Error(ErrorKind::Corrupt, o.db + ": the database is damaged (srs db recover " + o.db +
                                        " NEW.srsdb writes every scene that can still be read)");
}

/// srs db recover: a new database with every scene that can still be read.
void recover(const DbOptions& o) {
    std::optional<ProgressLine> line;
    const DatabaseRecovery r = recoverDatabase(o.db, o.dir, [&](std::size_t done, std::size_t n) {
        if (!line)
            line.emplace("recovering", n);
        line->update(done);
        return true;
    });
    line.reset();
    std::cout << "recovered " << r.recovered.size() << " of " << r.recovered.size() + r.lost.size()
              << " scenes of " << o.db << " into " << o.dir << '\n';
    if (!r.lost.empty()) {
        std::cout << "could not read " << r.lost.size() << ":\n";
        printUnreadable(r.lost, std::cout);
    }
}

/// calibrate, index, add-distractors, export: what the database holds beside its scenes.
void setupDbTools(CLI::App* db, const std::shared_ptr<DbOptions>& o) {
    const auto dbArg = [&](CLI::App* sub) { dbArgument(sub, o); };
    auto* calibrateCmd = db->add_subcommand(
        "calibrate",
        "Calibrate the decision's floors (t_%, D_min, D*_min) on the database's own "
        "cross-place comparisons and store the calibration, with "
        "decision.calibration_synthetic_views synthetic same-place views of its references "
        "made from their frames (docs/real_photos.md).");
    dbArg(calibrateCmd);
    calibrateCmd->add_option("--params", o->params,
                             "parameters JSON over the database's own (its decision.* rate)");
    addJsonOption(calibrateCmd, o->calibrateJson, "the calibration");
    calibrateCmd->callback([o] { calibrate(*o); });

    auto* indexCmd = db->add_subcommand(
        "index",
        "Build the shortlist index (VLAD vectors, docs/scale.md) if it is missing, or say what "
        "it holds; queries use it from shortlist.exhaustive_below references on.");
    dbArg(indexCmd);
    indexCmd->add_option("--params", o->params,
                         "parameters JSON over the database's own (its shortlist.*)");
    indexCmd->add_option("--threads", o->threads, "worker threads (0: all)")
        ->check(CLI::Range(0, 256));
    auto* rebuild = indexCmd->add_flag("--rebuild", o->rebuild,
                                       "train a new vocabulary and describe every scene again");
    indexCmd->add_flag("--drop", o->drop, "remove the index (queries are then exhaustive)")
        ->excludes(rebuild);
    indexCmd->callback([o] { index(*o); });

    auto* distractorCmd = db->add_subcommand(
        "add-distractors",
        "Add N distractor scenes: random views (crop, rotation, mirror, light) of the images "
        "under --from, encoded as single frames (docs/scale.md). Named distractor-SEED-i, so "
        "a second run with a larger N adds only the missing ones.");
    dbArg(distractorCmd);
    distractorCmd->add_option("--count", o->count, "distractors wanted in all")->required();
    distractorCmd->add_option("--seed", o->seed, "seed of the views")->check(seedValidator());
    distractorCmd->add_option("--from", o->from, "folders or image files to take views of")
        ->required();
    distractorCmd->add_option("--params", o->params,
                              "parameters JSON over the database's own (it may not change the "
                              "encoding of a database with scenes)");
    distractorCmd->add_option("--threads", o->threads, "worker threads (0: all)")
        ->check(CLI::Range(0, 256));
    distractorCmd->callback([o] { addDistractors(*o); });

    auto* paramsCmd = db->add_subcommand(
        "params",
        "Show the database's own parameters (those its scenes are encoded with, the base of "
        "every command on it), or --set FILE over them (the encoding may change only while "
        "the database holds no scene).");
    dbArg(paramsCmd);
    paramsCmd->add_option("--set", o->params, "parameters JSON to store over the database's own");
    paramsCmd->callback([o] { showOrSetParameters(*o); });

    auto* exportCmd = db->add_subcommand(
        "export", "Write every scene's Scene cell (.srsc) and scenes.json into DIR.");
    dbArg(exportCmd);
    exportCmd->add_option("dir", o->dir, "output folder")->required();
    exportCmd->callback([o] { exportScenes(*o); });

    auto* checkCmd = db->add_subcommand(
        "check",
        "Say what is damaged: integrity_check, and every scene read back whole (read-only).");
    dbArg(checkCmd);
    checkCmd->callback([o] { check(*o); });

    auto* recoverCmd = db->add_subcommand(
        "recover",
        "Write a new database OUT with every scene of DB that can still be read, and name the "
        "others (DB is only read).");
    dbArg(recoverCmd);
    recoverCmd->add_option("out", o->dir, "the new database (must not exist)")->required();
    recoverCmd->callback([o] { recover(*o); });
}

void setupDb(CLI::App& app) {
    auto o = std::make_shared<DbOptions>();
    auto* db = app.add_subcommand("db", "Create and curate a reference database (.srsdb, SQLite).");
    db->require_subcommand(1);
    setupDbScenes(db, o);
    setupDbTools(db, o);
}

const bool registered = registerCommand("db", setupDb);

}  // namespace
}  // namespace srs::cli
