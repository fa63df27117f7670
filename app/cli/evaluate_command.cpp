// srs evaluate <manifest.json> [--iterations N] [--variants LIST|all] [--json out.json]
//   [--markdown out.md] [--plot out.png] [--threads T] [--params p.json]:
// the experiments of thesis chapter 7 on a recognition manifest.
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "cli_common.hpp"
#include "command_registry.hpp"
#include "srs/database/database_parameters.hpp"
#include "srs/database/distractors.hpp"
#include "srs/database/reference_database.hpp"
#include "srs/database/scene_import.hpp"
#include "srs/error.hpp"
#include "srs/evaluation/evaluator.hpp"
#include "srs/image/image_io.hpp"

namespace srs::cli {
namespace {

struct EvaluateOptions {
    std::string manifest, params, markdown, plot, variants = "srs";
    JsonOption json;
    std::string distractors;
    std::size_t distractorCount = 0;
    std::vector<std::string> distractorsFrom;
    std::uint64_t distractorSeed = 7;
    bool shortlist = false;
    int iterations = -1;
    int threads = 0;
    double maxMinutes = 0;  ///< 0: no deadline
};

cv::Mat plotCurves(const EvaluationResult& r) {
    const int w = 760, h = 560, left = 70, top = 40, size = 440;
    cv::Mat img(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
    cv::rectangle(img, {left, top}, {left + size, top + size}, cv::Scalar(0, 0, 0), 1);
    for (int i = 0; i <= 10; ++i) {
        const int x = left + i * size / 10, y = top + size - i * size / 10;
        cv::line(img, {x, top + size}, {x, top + size + 5}, cv::Scalar(0, 0, 0));
        cv::line(img, {left - 5, y}, {left, y}, cv::Scalar(0, 0, 0));
        if (i % 2 == 0) {
            char b[8];
            std::snprintf(b, sizeof b, "%.1f", i / 10.0);
            cv::putText(img, b, {x - 12, top + size + 22}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
                        cv::Scalar(0, 0, 0));
            cv::putText(img, b, {left - 38, y + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
                        cv::Scalar(0, 0, 0));
        }
    }
    cv::putText(img, "recall", {left + size / 2 - 20, h - 12}, cv::FONT_HERSHEY_SIMPLEX, 0.5,
                cv::Scalar(0, 0, 0));
    cv::putText(img, "precision", {8, top - 12}, cv::FONT_HERSHEY_SIMPLEX, 0.5,
                cv::Scalar(0, 0, 0));
    cv::putText(img, "Precision-recall over the candidate score: " + r.dataset, {left, 24},
                cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0));
    const cv::Scalar palette[] = {{200, 60, 20}, {40, 40, 220},  {30, 150, 30},
                                  {0, 140, 255}, {160, 40, 160}, {120, 120, 0},
                                  {0, 0, 0},     {90, 90, 200},  {40, 180, 180}};
    int legend = 0;
    for (std::size_t v = 0; v < r.variants.size(); ++v) {
        const auto& var = r.variants[v];
        const cv::Scalar colour = palette[v % (sizeof palette / sizeof palette[0])];
        cv::Point previous(left, top);
        bool first = true;
        for (const auto& p : var.pr.points) {
            const cv::Point q(left + static_cast<int>(std::lround(p.recall * size)),
                              top + size - static_cast<int>(std::lround(p.precision * size)));
            if (!first)
                cv::line(img, previous, q, colour, 2, cv::LINE_AA);
            previous = q;
            first = false;
        }
        char b[96];
        std::snprintf(b, sizeof b, "%s  AP %.3f", var.name.c_str(), var.pr.averagePrecision);
        cv::line(img, {left + size + 20, top + 14 + legend * 22},
                 {left + size + 45, top + 14 + legend * 22}, colour, 2);
        cv::putText(img, b, {left + size + 52, top + 18 + legend * 22}, cv::FONT_HERSHEY_SIMPLEX,
                    0.45, cv::Scalar(0, 0, 0));
        ++legend;
    }
    return img;
}

/// --distractors N (digits, and no such file): a count of distractors to make.
bool isCount(const std::string& s) {
    return !s.empty() && s.size() <= 9 &&
           std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); }) &&
           !std::filesystem::exists(s);
}

/// The distractors of --distractors: made now (a count), or read from a database.
std::vector<ReferenceScene> distractorsOf(const EvaluateOptions& o, const Parameters& base) {
    std::vector<ReferenceScene> distractors;
    if (isCount(o.distractors)) {
        // N distractors made now, as srs db add-distractors would add them
        if (o.distractorsFrom.empty())
            throwBadInput("srs evaluate: --distractors " + o.distractors +
                          " makes the distractors from images: give them with --distractors-from "
                          "DIR...");
        const auto sources = readDistractorSources(
            {o.distractorsFrom.begin(), o.distractorsFrom.end()}, ImageLimits::from(base.image));
        for (const auto& s : sources.skipped)
            std::cerr << "srs evaluate: warning: " << s << '\n';
        const std::size_t count = std::stoull(o.distractors);
        ProgressLine progress("srs evaluate: encoding distractors", count);
        distractors = encodeDistractorReferences(
            sources, o.distractorSeed, count, base, o.threads,
            [&](std::size_t done, std::size_t) { progress.update(done); });
    } else if (!o.distractors.empty()) {
        // the distractor scenes of a database (srs db add-distractors), in id order
        const auto db = ReferenceDatabase::open(o.distractors);
        std::vector<std::string> skipped;
        for (auto& r : loadReferences(db, &skipped)) {
            if (o.distractorCount > 0 && distractors.size() >= o.distractorCount)
                break;
            distractors.push_back(std::move(r));
        }
        for (const auto& s : skipped)
            std::cerr << "srs evaluate: warning: " << s << '\n';
        if (o.distractorCount > distractors.size())
            throwBadInput(o.distractors + " holds " + std::to_string(distractors.size()) +
                          " readable scenes, fewer than --distractor-count " +
                          std::to_string(o.distractorCount));
    }
    return distractors;
}

void runEvaluate(const EvaluateOptions& o) {
    // with --distractors DB, the database's own parameters are the base (--params over
    // them), as in every command on a database (database_parameters.hpp)
    const Parameters base =
        !o.distractors.empty() && !isCount(o.distractors)
            ? databaseParameters(ReferenceDatabase::open(o.distractors), o.params).parameters
            : parametersFromOption(o.params);
    const auto manifest = readRecognitionManifest(o.manifest);
    EvaluationOptions options;
    options.variants = variantsFromList(o.variants);
    options.iterations = o.iterations > 0 ? o.iterations : base.evaluation.iterations;
    options.threads = o.threads;
    // one progress line per stage (encoding, matching, deciding), each with its estimate
    auto line = std::make_shared<std::unique_ptr<ProgressLine>>();
    auto lineStage = std::make_shared<std::string>();
    options.progress = [line, lineStage](const std::string& stage, std::size_t done,
                                         std::size_t total) {
        if (!*line || *lineStage != stage) {
            line->reset();  // ends the previous stage's line
            *line = std::make_unique<ProgressLine>("srs evaluate: " + stage, total);
            *lineStage = stage;
        }
        (*line)->update(done);
        if (done == total)
            line->reset();
    };
    options.distractors = distractorsOf(o, base);
    options.shortlist = o.shortlist;
    if (o.maxMinutes > 0) {
        const auto deadline = std::chrono::steady_clock::now() +
                              std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                  std::chrono::duration<double, std::ratio<60>>(o.maxMinutes));
        options.stopRequested = [deadline] { return std::chrono::steady_clock::now() > deadline; };
    }
    const auto result = [&] {
        try {
            return evaluateRecognition(manifest, base, options);
        } catch (const Error& e) {
            if (options.stopRequested && options.stopRequested()) {
                std::ostringstream message;
                message << "srs evaluate: --max-minutes " << o.maxMinutes << " passed: " << e.what()
                        << " (nothing written)";
                throwBadInput(message.str());
            }
            throw;
        }
    }();
    // everything computed: now write (a failure above writes nothing)
    if (o.json.given() && !o.json.toStdout())
        writeTextFile(o.json.file, evaluationToJson(result) + "\n");
    if (!o.markdown.empty())
        writeTextFile(o.markdown, evaluationToMarkdown(result));
    if (!o.plot.empty())
        writeImage(o.plot, plotCurves(result));
    if (o.json.toStdout())
        emitJson(evaluationToJson(result), {}, std::cerr);  // stdout: the JSON only
    else
        std::cout << evaluationToMarkdown(result);
}

void setupEvaluate(CLI::App& app) {
    auto o = std::make_shared<EvaluateOptions>();
    auto* sub = app.add_subcommand(
        "evaluate",
        "The thesis's evaluation (chapter 7): build the reference database from a recognition "
        "manifest, "
        "decide every test N_iter times (run k uses seed k), report P_acc, P_rej, P_overall (eq "
        "7.1, 7.2), "
        "AUC and recall at 100% precision per variant. Variants: srs simp10 simp5 dis_x dis_y "
        "dis_z en_x en_y "
        "en_z dis_gs dis_sat dis_hue en_gs en_sat en_hue bow no_roi no_depth_weight, or all.");
    sub->add_option("manifest", o->manifest, "recognition manifest (manifest.json)")->required();
    sub->add_option("--iterations", o->iterations, "N_iter (default: evaluation.iterations = 20)")
        ->check(CLI::Range(1, 100000));
    sub->add_option("--variants", o->variants,
                    "comma-separated variant names, or all (default srs)");
    addJsonOption(sub, o->json, "the full result");
    sub->add_option("--markdown", o->markdown, "write the tables as Markdown");
    sub->add_option("--plot", o->plot, "write the precision-recall curves as PNG");
    sub->add_option("--threads", o->threads, "worker threads (0: all)")->check(CLI::Range(0, 256));
    sub->add_option("--distractors", o->distractors,
                    "DB: a database whose scenes are added to the references as distractors (srs "
                    "db add-distractors; encoded with the same parameters); or N: N distractors "
                    "made now from the images of --distractors-from, as add-distractors makes "
                    "them");
    sub->add_option("--distractor-count", o->distractorCount,
                    "only the first N scenes of the --distractors database (default: all)");
    sub->add_option("--distractors-from", o->distractorsFrom,
                    "folders or image files to take the views of --distractors N from");
    sub->add_option("--distractor-seed", o->distractorSeed,
                    "seed of the views of --distractors N (default 7)")
        ->check(seedValidator());
    sub->add_option("--max-minutes", o->maxMinutes,
                    "stop when the evaluation has run this long, with exit 2 and no output "
                    "(default: no limit)")
        ->check(CLI::Range(0.0, 1e6));
    sub->add_flag("--shortlist", o->shortlist,
                  "compare each test only with the shortlist.k references its VLAD vector ranks "
                  "first (docs/scale.md)");
    sub->add_option("--params", o->params,
                    "parameters JSON (the manifest's own parameters apply on top)");
    sub->callback([o] { runEvaluate(*o); });
}

const bool registered = registerCommand("evaluate", setupEvaluate);

}  // namespace
}  // namespace srs::cli
