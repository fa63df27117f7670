// srs query <db> <f1> [<f2>] [--seed N] [--json] [--draw out.png] [--tables DIR]:
// a test scene against every reference, reported like thesis Appendix D.
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <optional>
#include "cli_common.hpp"
#include "command_registry.hpp"
#include "srs/database/calibrated_query.hpp"
#include "srs/database/database_parameters.hpp"
#include "srs/database/scene_import.hpp"
#include "srs/database/shortlist.hpp"
#include "srs/decision/decision_tables.hpp"
#include "srs/error.hpp"
#include "srs/features/feature_drawing.hpp"
#include "srs/image/image_io.hpp"
#include "srs/scene/decision_calibration.hpp"
#include "srs/scene/explanation.hpp"
#include "srs/scene/scene_encoder.hpp"

namespace srs::cli {
namespace {

struct QueryOptions {
    std::string db, f1, f2, params, draw, tables, variant = "srs";
    std::uint64_t seed = 0;
    int threads = 0;
    JsonOption json;
    bool quiet = false;
    bool exhaustive = false;
    bool shortlist = false;
};

void printAppendixD(const QueryResult& q, const Parameters& p, std::size_t nRef,
                    std::ostream& out) {
    const auto& t = q.trace;
    const auto& fp = p.features;
    char line[256];
    out << "***** Scene Recognition Strategy (srs) *****\n\n";
    out << "Running scene matching routines with " << nRef << " reference scenes... done ("
        << static_cast<int>(q.milliseconds) << " ms).\n";
    out << "***** Global Statistics *****\n";
    out << "Threshold for SURF matching: " << fp.dRatio << "\n";
    std::snprintf(line, sizeof line, "Threshold (adaptive) for decision metric: %.6g\n", t.dT);
    out << line;
    out << "Threshold for statistical significance: " << p.decision.tRankCap << "\n";
    out << "Absolute min for decision metric: " << t.dMinUsed
        << (t.ambiguous ? " (D*_min: ambiguous)" : "") << "\n";
    out << "Threshold for RANSAC tolerance: " << fp.ransacTolerance << "\n";
    out << "Number of RANSAC iterations performed: " << fp.ransacRuns << "\n";
    out << "Threshold for min RANSAC points: " << fp.ransacMinPoints
        << ", Points per RANSAC trials used: " << fp.ransacPointsPerTrial << "\n";
    if (!t.candidate) {
        out << "The reference database is empty.\n";
        return;
    }
    const auto& c = t.pi[*t.candidate];
    out << "Number of matches found: " << c.matches << "\n";
    std::snprintf(line, sizeof line, "Percentage of matches found: %.6g percent\n", c.nPercent);
    out << line;
    out << "***** Detailed results (candidate " << c.referenceId << ") *****\n";
    const char* axis[3] = {"x coordinate", "y coordinate", "depth"};
    for (int i = 0; i < 3; ++i) {
        if (!c.available[static_cast<std::size_t>(i)]) {
            out << "Spearman's rho / Kendall's tau for depth: unavailable (single-frame scene)\n";
            continue;
        }
        std::snprintf(line, sizeof line,
                      "Spearman's rho for %s: %.6g%s\nKendall's tau for %s: %.6g%s\n", axis[i],
                      c.rho[static_cast<std::size_t>(i)],
                      c.rhoDefined[static_cast<std::size_t>(i)] ? "" : " (undefined)", axis[i],
                      c.tau[static_cast<std::size_t>(i)],
                      c.tauDefined[static_cast<std::size_t>(i)] ? "" : " (undefined)");
        out << line;
    }
    const int k = c.available[2] ? 3 : 2;
    double sr = 0, st = 0;
    for (int i = 0; i < k; ++i) {
        sr += c.rho[static_cast<std::size_t>(i)] / k;
        st += c.tau[static_cast<std::size_t>(i)] / k;
    }
    std::snprintf(line, sizeof line,
                  "matched weighted Global correlation using Spearman's rho: %.6g\n"
                  "matched weighted Global correlation using Kendall's tau: %.6g\n"
                  "Mean of the Global correlation (G_cand): %.6g\n",
                  c.nPercent / 200 * sr, c.nPercent / 200 * st, t.gCand);
    out << line;
    out << "***** Match Decision *****\n";
    if (const auto* m = t.match())
        out << "Match is found with: " << m->referenceId
            << (m->place != m->referenceId ? " (place " + m->place + ")" : "") << "\n";
    else
        out << "No reliable matches were found in the database.\n";
    out << "\nWhy:\n" << t.explanation() << '\n';
}

/// --draw: the candidate's verified correspondences, the reference left (Fig D.1).
void drawCandidate(const ReferenceDatabase& db, const ReferenceScene& candidate,
                   const SceneComparison& comparison, const SceneCapture& capture,
                   const Parameters& parameters, const std::string& file) {
    const auto& ref = db.scene(*db.findScene(candidate.id));
    cv::Mat refImage;
    if (!ref.summary.framePaths.empty() && std::filesystem::exists(ref.summary.framePaths[0]))
        refImage = readImage(ref.summary.framePaths[0], ImageLimits::from(parameters.image)).bgr;
    else
        refImage = cv::Mat(ref.cell.frameSize, CV_8UC3, cv::Scalar(40, 40, 40));
    std::vector<cv::Point2f> p1, p2;
    for (const auto& m : comparison.matching.rows) {
        p1.emplace_back(static_cast<float>(m.x2),
                        static_cast<float>(m.y2));  // reference on the left (Fig D.1)
        p2.emplace_back(static_cast<float>(m.x1), static_cast<float>(m.y1));
    }
    writeImage(file, drawCorrespondences(refImage, capture.f1, p1, p2));
}

/// srs query's JSON: the decision trace, the explanation's findings, the search and its
/// timing, the test's encoding and the parameters.
nlohmann::ordered_json queryJson(const QueryOptions& o, const SceneEncoding& encoded,
                                 const Variant& variant, const DatabaseQuery& dq,
                                 const Explanation& explanation,
                                 const std::optional<DecisionCalibration>& calibration,
                                 const Parameters& parameters) {
    auto j = nlohmann::ordered_json::parse(dq.result.trace.toJson());
    const auto e = nlohmann::ordered_json::parse(explanationToJson(explanation));
    j["findings"] = e["findings"];
    j["counterfactuals"] = e["counterfactuals"];
    j["cause"] = e["cause"];
    j["test"] = {o.f1};
    if (!o.f2.empty())
        j["test"].push_back(o.f2);
    j["database"] = o.db;
    j["seed"] = o.seed;
    j["test_keypoints"] = encoded.cell.keypointCount(variant.channels);
    j["test_has_depth"] = encoded.cell.hasDepth;
    j["query_ms"] = dq.result.milliseconds;
    j["search"] = dq.search;
    j["database_scenes"] = dq.databaseScenes;
    j["timing"] = {{"index_ms", dq.timing.indexMs},   {"shortlist_ms", dq.timing.shortlistMs},
                   {"load_ms", dq.timing.loadMs},     {"compare_ms", dq.timing.compareMs},
                   {"decide_ms", dq.timing.decideMs}, {"total_ms", dq.timing.totalMs}};
    auto shortlist = nlohmann::ordered_json::array();
    for (const auto& hit : dq.shortlist) {  // the compared scenes' names, by id
        std::string name;
        for (std::size_t r = 0; r < dq.sceneIds.size(); ++r)
            if (dq.sceneIds[r] == hit.sceneId)
                name = dq.references[r].id;
        shortlist.push_back({{"scene_id", hit.sceneId}, {"name", name}, {"score", hit.score}});
    }
    j["shortlist"] = shortlist;
    j["search_notes"] = dq.notes;
    j["warnings"] = encoded.warnings;
    j["skipped_references"] = dq.skipped;
    j["working_size"] = {encoded.cell.workingSize.width, encoded.cell.workingSize.height};
    if (calibration)
        j["calibration"] = nlohmann::ordered_json::parse(calibrationToJson(*calibration));
    j["parameters_profile"] = explanation.parametersProfile;
    j["parameters"] = nlohmann::ordered_json::parse(toJson(parameters));
    return j;
}

void runQuery(const QueryOptions& o) {
    const Variant variant = variantFromName(o.variant);
    if (variant.rule == DecisionRule::BagOfWords)
        throwBadInput("srs query: the bow variant runs in srs evaluate");
    // no_roi and no_depth_weight encode differently from the references of a database
    // (which keep one encoding): never a silent mix (issue 16).
    if (!variant.useRoi || !variant.useDepthWeight)
        throwBadInput("srs query: variant " + variant.name + " encodes the test " +
                      (variant.useRoi ? "without depth weighting" : "without ROIs") +
                      ", but the references of " + o.db +
                      " are encoded with them; compare like with like in srs evaluate --variants " +
                      variant.name + " (which encodes the references that way too)");
    auto db = ReferenceDatabase::open(o.db);
    if (db.sceneCount() == 0)
        throwBadInput(o.db + ": the database holds no scene to compare with (srs db add)");
    // the database's own parameters, --params over them (database_parameters.hpp)
    const DatabaseParameters inUse = databaseParameters(db, o.params);
    const Parameters& parameters = inUse.parameters;
    const SceneCapture capture = loadSceneCapture(o.f1, o.f2, ImageLimits::from(parameters.image));
    EncodingOptions encoding = EncodingOptions::fromVariant(variant);
    const auto encoded = encodeScene(capture, parameters, encoding);
    const SearchMode mode = o.exhaustive  ? SearchMode::Exhaustive
                            : o.shortlist ? SearchMode::Shortlist
                                          : SearchMode::Auto;
    std::optional<DecisionCalibration> calibration;
    DatabaseQuery dq;
    if (parameters.decision.calibrated) {
        auto calibrated = queryDatabaseCalibrated(db, encoded.cell, parameters, variant, o.seed,
                                                  o.threads, mode, true, o.db);
        dq = std::move(calibrated.query);
        calibration = std::move(calibrated.calibration);
    } else {
        dq = queryDatabase(db, encoded.cell, parameters, variant, o.seed, o.threads, mode, true);
    }
    for (const auto& s : dq.skipped)
        std::cerr << "srs query: warning: " << s << '\n';
    for (const auto& n : dq.notes)
        std::cerr << "srs query: " << n << '\n';
    if (dq.references.empty())
        throwBadInput(o.db + ": no scene of the database could be read to compare with");
    const auto& references = dq.references;
    const QueryResult& q = dq.result;
    if (!o.draw.empty() && q.trace.candidate)
        drawCandidate(db, references[*q.trace.candidate], q.comparisons[*q.trace.candidate],
                      capture, parameters, o.draw);
    if (!o.tables.empty()) {
        nlohmann::ordered_json context;
        context["test"] = {o.f1};
        if (!o.f2.empty())
            context["test"].push_back(o.f2);
        context["database"] = o.db;
        context["seed"] = o.seed;
        (void)writeDecisionTables(q.trace, o.tables, toJson(parameters), context.dump());
    }
    Explanation explanation =
        explainQuery(encoded.cell, &encoded, references, &q.comparisons, q.trace, parameters);
    explanation.parametersProfile = inUse.profile;
    if (o.json.given()) {
        const auto j = queryJson(o, encoded, variant, dq, explanation, calibration, parameters);
        emitJson(j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace),
                 o.json.file, std::cout);
        if (o.json.toStdout())
            return;
    }
    printAppendixD(q, parameters, references.size(), std::cout);
    std::cout << "Search: " << dq.search << "\n";
    if (o.quiet) {
        for (const auto& w : encoded.warnings)
            std::cout << "warning (test scene): " << w << '\n';
        return;
    }
    std::cout << '\n' << explanationToText(explanation);
    std::cout << "\nParameters (" << inUse.profile << "; encoding hash "
              << encodingHashHex(parameters) << ", seed " << o.seed << "):\n"
              << toJson(parameters, -1) << '\n';
}

void setupQuery(CLI::App& app) {
    auto o = std::make_shared<QueryOptions>();
    auto* sub = app.add_subcommand("query",
                                   "Recognise a test scene against a reference database: the "
                                   "Appendix D report, the decision trace and its explanation.");
    sub->add_option("db", o->db, "reference database (.srsdb)")->required();
    sub->add_option("f1", o->f1, "test frame 1")->required();
    sub->add_option("f2", o->f2, "test frame 2 (camera moved sideways; optional)");
    sub->add_option("--seed", o->seed, "RANSAC seed (run k of N_iter uses seed k)")
        ->check(seedValidator());
    sub->add_option("--variant", o->variant,
                    "srs, simp10, simp5, dis_x, ..., en_hue (see srs evaluate)");
    sub->add_option("--threads", o->threads, "worker threads over the references (0: all)")
        ->check(CLI::Range(0, 256));
    sub->add_option("--params", o->params,
                    "parameters JSON, over the database's own (it may not change the encoding)");
    sub->add_option("--draw", o->draw,
                    "PNG: the candidate reference beside the test, cyan correspondences");
    sub->add_option("--tables", o->tables,
                    "directory: Π_s, Δ_s, Ξ_s as pi.csv, delta.csv, xi.csv and decision.json");
    addJsonOption(sub, o->json, "the decision trace, with findings and counterfactuals,");
    sub->add_flag("--quiet", o->quiet, "only the Appendix D report and its explanation");
    auto* exhaustive = sub->add_flag(
        "--exhaustive", o->exhaustive,
        "compare every reference (the thesis), even when the database has a shortlist index");
    sub->add_flag("--shortlist", o->shortlist,
                  "compare only the shortlist.k references the shortlist index ranks first, "
                  "whatever the database's size (default: from shortlist.exhaustive_below on)")
        ->excludes(exhaustive);
    sub->callback([o] { runQuery(*o); });
}

const bool registered = registerCommand("query", setupQuery);

}  // namespace
}  // namespace srs::cli
