// srs decide <pi.csv> [--params p.json] [--variant NAME] [--json]:
// the scene decision of thesis chapter 6 on a Π_s table.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "command_registry.hpp"
#include "srs/decision/match_statistics_csv.hpp"
#include "srs/decision/scene_decision.hpp"
#include "srs/error.hpp"
#include "srs/variant.hpp"

namespace srs::cli {

namespace {

struct DecideOptions {
    std::string table;
    std::string params;
    std::string variant = "srs";
    JsonOption json;
};

std::string cell(double x, int decimals) {
    if (std::isnan(x))
        return "n/a";
    char b[64];
    std::snprintf(b, sizeof b, "%.*f", decimals, x);
    return b;
}

void printReport(const DecisionTrace& t, std::ostream& out) {
    out << "Match statistic matrix Π_s (" << t.pi.size() << " rows, variant " << t.variant.name
        << ")\n";
    out << "  mark id                      N%     Sρx    Sρy    Sρz    Kτx    Kτy    Kτz    G_c\n";
    for (std::size_t i = 0; i < t.pi.size(); ++i) {
        const auto& r = t.pi[i];
        const bool inDelta = std::find(t.delta.begin(), t.delta.end(), i) != t.delta.end();
        const bool isCand = t.candidate && *t.candidate == i;
        char line[256];
        std::snprintf(line, sizeof line, "  %c%c   %-20.20s %6.1f", isCand ? '*' : ' ',
                      inDelta ? 'D' : ' ', r.referenceId.c_str(), r.nPercent);
        out << line;
        for (int k = 0; k < 3; ++k)
            out << "  " << (r.available[k] ? cell(r.rho[k], 2) : " n/a");
        for (int k = 0; k < 3; ++k)
            out << "  " << (r.available[k] ? cell(r.tau[k], 2) : " n/a");
        out << "  " << cell(r.gc, 3) << '\n';
    }
    out << "  (* candidate, D row of Δ_s)\n";
    if (t.variant.rule == DecisionRule::Srs) {
        out << "Δ_s: ";
        for (std::size_t k = 0; k < t.delta.size(); ++k)
            out << (k ? ", " : "") << t.pi[t.delta[k]].referenceId;
        out << (t.delta.empty() ? "(empty)" : "") << '\n';
        out << "Ξ_s: [" << cell(t.xi.nPercent, 1);
        for (int k = 0; k < 3; ++k)
            out << ' ' << cell(t.xi.rho[k], 2);
        for (int k = 0; k < 3; ++k)
            out << ' ' << cell(t.xi.tau[k], 2);
        out << "]\n";
        out << "t_rank: " << cell(t.tRank(), 3) << "  (Spearman " << cell(t.tRankRho, 3)
            << ", Kendall " << cell(t.tRankTau, 3) << ")\n";
        out << "D_t: " << cell(t.dT, 3) << "\nD_min used: " << cell(t.dMinUsed, 3)
            << "\nambiguous: " << (t.ambiguous ? "yes" : "no") << '\n';
    }
    out << "G_cand: " << cell(t.gCand, 3) << '\n';
    out << "decision: " << toString(t.decision) << '\n';
    out << "match: " << (t.match() ? t.match()->referenceId : std::string("none")) << '\n';
    out << "\nWhy:\n" << t.explanation() << '\n';
}

void runDecide(const DecideOptions& o) {
    const Parameters parameters = parametersFromOption(o.params);
    const Variant variant = variantFromName(o.variant);
    if (variant.rule == DecisionRule::BagOfWords || variant.changesEncoding())
        throwBadInput("variant \"" + o.variant +
                      "\" acts at encoding or retrieval, not on a Π_s table; use srs evaluate");
    auto table = readMatchStatisticsCsv(o.table);
    const DecisionTrace trace = decideScene(std::move(table.rows), parameters.decision, variant);
    if (o.json.given()) {
        auto j = nlohmann::ordered_json::parse(trace.toJson());
        j["input"] = o.table;
        j["parameters"] = nlohmann::ordered_json::parse(toJson(parameters));
        emitJson(j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace),
                 o.json.file, std::cout);
        if (o.json.toStdout())
            return;
    }
    printReport(trace, std::cout);
    std::cout << "\nParameters:\n" << toJson(parameters) << '\n';
}

void setupDecide(CLI::App& app) {
    auto options = std::make_shared<DecideOptions>();
    auto* sub = app.add_subcommand(
        "decide",
        "Decide a test scene from its match statistic matrix Π_s (thesis sec 6.2): candidate, "
        "Δ_s, Ξ_s, t_rank, D_t, D_min, ACCEPT/REJECT and why.\n"
        "Input CSV header: id,N%,Srho_x,Srho_y,Srho_z,Ktau_x,Ktau_y,Ktau_z[,Gc]; one row per "
        "reference. Gc, when present, is checked against eq 6.3 within the printed precision; "
        "the recomputed value is used. Empty Srho_z and Ktau_z cells mean no depth (single "
        "frame): z is left out. Exit 0 when a decision was made, 2 on bad input.");
    sub->add_option("table", options->table, "Π_s as CSV")->required();
    sub->add_option("--params", options->params,
                    "parameters JSON (partial is fine; see `srs params`)");
    sub->add_option("--variant", options->variant,
                    "srs (default), simp10, simp5, dis_x, dis_y, dis_z, en_x, en_y, en_z");
    addJsonOption(sub, options->json, "the decision, one object,");
    sub->callback([options] { runDecide(*options); });
}

const bool registered = registerCommand("decide", setupDecide);

}  // namespace

}  // namespace srs::cli
