#include "srs/decision/decision_tables.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <system_error>
#include <vector>

#include "srs/decision/match_statistics_csv.hpp"
#include "srs/error.hpp"
#include "srs/file_system.hpp"
#include "srs/parameters.hpp"

namespace srs {

namespace {

const char* const kXiColumns[7] = {"N%Xi",   "Srho_x", "Srho_y", "Srho_z",
                                   "Ktau_x", "Ktau_y", "Ktau_z"};

nlohmann::ordered_json parseObject(std::string_view text, const char* what) {
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(text, nullptr, false);
    if (j.is_discarded() || !j.is_object())
        throwBadInput(std::string("decision tables: the ") + what + " is not a JSON object");
    return j;
}

void writeFile(const std::filesystem::path& file, const std::string& text) {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    if (!out)
        throw Error(ErrorKind::Io, file.string() + ": cannot open for writing");
    out << text;
    out.flush();
    if (!out)
        throw Error(ErrorKind::Io, file.string() + ": write failed");
}

}  // namespace

std::string deltaToCsv(const DecisionTrace& trace) {
    std::vector<MatchStatisticRow> rows;
    rows.reserve(trace.delta.size());
    for (const std::size_t r : trace.delta)
        rows.push_back(trace.pi.at(r));
    // the row format of pi.csv, each line prefixed by the rank and the Π_s row
    const std::string body = matchStatisticsToCsv(rows);
    std::istringstream lines(body);
    std::string line;
    std::ostringstream out;
    std::getline(lines, line);
    out << "rank,pi_row," << line << '\n';
    for (std::size_t k = 0; k < trace.delta.size() && std::getline(lines, line); ++k)
        out << (k + 1) << ',' << (trace.delta[k] + 1) << ',' << line << '\n';
    return out.str();
}

std::string xiToCsv(const DecisionTrace& trace) {
    const auto& xi = trace.xi;
    const double values[7] = {xi.nPercent, xi.rho[0], xi.rho[1], xi.rho[2],
                              xi.tau[0],   xi.tau[1], xi.tau[2]};
    std::ostringstream out;
    out.precision(10);
    for (int i = 0; i < 7; ++i)
        out << (i > 0 ? "," : "") << kXiColumns[i];
    out << '\n';
    for (int i = 0; i < 7; ++i) {
        if (i > 0)
            out << ',';
        if (!std::isnan(values[i]))
            out << values[i];
    }
    out << '\n';
    return out.str();
}

std::string decisionTablesToJson(const DecisionTrace& trace, std::string_view parametersJson,
                                 std::string_view contextJson, int indent) {
    using nlohmann::ordered_json;
    ordered_json j =
        contextJson.empty() ? ordered_json::object() : parseObject(contextJson, "context JSON");
    const ordered_json traceJson = ordered_json::parse(trace.toJson(-1));
    for (const auto& [key, value] : traceJson.items())
        j[key] = value;
    ordered_json columns = ordered_json::array();
    for (const char* c : kXiColumns)
        columns.push_back(c);
    j["xi_columns"] = columns;
    ordered_json deltaRows = ordered_json::array();
    for (const std::size_t r : trace.delta)
        deltaRows.push_back(r + 1);
    j["delta_rows"] = deltaRows;
    if (parametersJson.empty()) {
        Parameters p;
        p.decision = trace.parameters;
        j["parameters"] = {{"decision", ordered_json::parse(toJson(p, -1))["decision"]}};
    } else {
        j["parameters"] = parseObject(parametersJson, "parameters JSON");
    }
    return j.dump(indent, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

DecisionTableFiles writeDecisionTables(const DecisionTrace& trace,
                                       const std::filesystem::path& directory,
                                       std::string_view parametersJson,
                                       std::string_view contextJson) {
    // build everything first: a bad JSON argument writes nothing
    const std::string json = decisionTablesToJson(trace, parametersJson, contextJson);
    makeOutputFolder(directory);
    DecisionTableFiles files{directory / "pi.csv", directory / "delta.csv", directory / "xi.csv",
                             directory / "decision.json"};
    writeFile(files.pi, matchStatisticsToCsv(trace.pi));
    writeFile(files.delta, deltaToCsv(trace));
    writeFile(files.xi, xiToCsv(trace));
    writeFile(files.json, json + '\n');
    return files;
}

}  // namespace srs
