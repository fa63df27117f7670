#include "srs/decision/decision_trace.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

namespace srs {

namespace {

std::string fixed(double x, int decimals) {
    if (std::isnan(x))
        return "n/a";
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, x);
    return buffer;
}

std::string rowName(const DecisionTrace& t, std::size_t i) {
    return "row " + std::to_string(i + 1) + " (" + t.pi[i].referenceId + ")";
}

std::string rowList(const DecisionTrace& t, const std::vector<std::size_t>& rows) {
    if (rows.empty())
        return "none";
    std::string s;
    for (std::size_t k = 0; k < rows.size(); ++k) {
        if (k > 0)
            s += ", ";
        s += rowName(t, rows[k]);
    }
    return s;
}

nlohmann::ordered_json numberOrNull(double x) {
    return std::isnan(x) ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(x);
}

const char* const kRhoNames[3] = {"Srho_x", "Srho_y", "Srho_z"};
const char* const kTauNames[3] = {"Ktau_x", "Ktau_y", "Ktau_z"};

}  // namespace

const char* toString(SceneDecision d) {
    return d == SceneDecision::Accept ? "ACCEPT" : "REJECT";
}

const MatchStatisticRow* DecisionTrace::match() const {
    return accepted() && candidate ? &pi[*candidate] : nullptr;
}

std::string DecisionTrace::explanation() const {
    std::ostringstream out;
    const auto& p = parameters;
    for (const auto& n : notes)
        out << n << '\n';
    if (pi.empty()) {
        out << "The reference database is empty (Π_s has no rows): nothing can match, REJECT.";
        return out.str();
    }
    const std::size_t c = *candidate;
    const auto& cand = pi[c];
    const bool noZ = !cand.available[2];
    if (noZ)
        out << "The depth dimension z is unavailable (single-frame scene): the means run over x "
               "and y only.\n";
    if (variant.dimensions != DimensionMask{true, true, true}) {
        out << "Variant " << variant.name << ": the rank correlations use only";
        for (int i = 0; i < 3; ++i)
            if (variant.dimensions[i])
                out << ' ' << "xyz"[i];
        out << ".\n";
    }
    if (variant.rule == DecisionRule::Simple) {
        out << "SimpSRS@" << fixed(variant.simplePercent, 0)
            << "%: the candidate is the reference with the most matches, " << rowName(*this, c)
            << " with N%cand = " << fixed(cand.nPercent, 1)
            << "%; the rank correlations are ignored.\n";
        out << toString(decision) << ": N%cand " << (accepted() ? ">" : "<=") << ' '
            << fixed(variant.simplePercent, 1) << "%.";
        return out.str();
    }
    out << "Π_s has " << pi.size() << " row" << (pi.size() == 1 ? "" : "s") << ". The candidate is "
        << rowName(*this, c) << " with the largest G_c, G_cand = " << fixed(gCand, 3)
        << " (N% = " << fixed(cand.nPercent, 1) << ").\n";
    out << "Δ_s: " << percentPassed.size() << " row"
        << (percentPassed.size() == 1 ? " has" : "s have") << " N% > t_% = " << fixed(p.tPercent, 1)
        << "; the N_top = " << p.nTop << " largest G_c are " << rowList(*this, topGc)
        << "; both: " << rowList(*this, delta) << ".\n";
    if (ambiguous) {
        out << "Δ_s is empty, so the scene is ambiguous (sec 6.2.4): D_t = G_cand = "
            << fixed(dT, 3) << " and D_min is raised to D*_min = " << fixed(dMinUsed, 3) << ".\n";
        out << toString(decision) << ": G_cand = " << fixed(gCand, 3)
            << (gCand >= dMinUsed ? " >= " : " < ") << "D*_min = " << fixed(dMinUsed, 3) << '.';
        return out.str();
    }
    if (candidateInDelta)
        out << "N%Ξ = N%cand = " << fixed(xi.nPercent, 1) << " (the candidate is in Δ_s).\n";
    else
        out << "The candidate is not in Δ_s, so N%Ξ = the largest N% in Δ_s = "
            << fixed(xi.nPercent, 1) << " (eq 6.14): the candidate is likely unreliable.\n";
    out << "t_rank: med(Σ_ρΔ) = " << fixed(medianRho, 3) << ", med(Λ_τΔ) = " << fixed(medianTau, 3)
        << ", cap " << fixed(p.tRankCap, 2) << "; ";
    if (p.tRankRule == TRankRule::PerFamily)
        out << "Spearman entries must exceed " << fixed(tRankRho, 3) << ", Kendall entries "
            << fixed(tRankTau, 3) << " (rule per_family).\n";
    else
        out << "every entry must exceed t_rank = " << fixed(tRankRho, 3)
            << " (rule min_of_families).\n";
    for (int family = 0; family < 2; ++family) {
        for (int i = 0; i < 3; ++i) {
            const auto& e = family == 0 ? rhoEntries[i] : tauEntries[i];
            if (!e.active)
                continue;
            const double value = family == 0 ? xi.rho[i] : xi.tau[i];
            out << "  " << (family == 0 ? "Sρ" : "Kτ") << "xyz"[i] << "Ξ = " << fixed(value, 2);
            if (e.fallback)
                out << ": no Δ_s entry above t_rank, so the median of the whole column\n";
            else
                out << ": median of " << e.above.size() << " entr"
                    << (e.above.size() == 1 ? "y" : "ies") << " above t_rank, from "
                    << rowList(*this, e.above) << '\n';
        }
    }
    out << "D_t = " << fixed(xi.nPercent, 1)
        << "/200 × (mean Sρ + mean Kτ of Ξ_s) = " << fixed(dT, 3) << ".\n";
    out << toString(decision) << ": G_cand = " << fixed(gCand, 3);
    if (accepted()) {
        out << " >= D_t = " << fixed(dT, 3) << " and >= D_min = " << fixed(dMinUsed, 3)
            << "; the test scene matches " << cand.referenceId << '.';
    } else if (gCand < dMinUsed) {
        out << " < D_min = " << fixed(dMinUsed, 3) << '.';
    } else {
        out << " < D_t = " << fixed(dT, 3)
            << ": the candidate's rank correlations are weaker than those of the best few matches.";
    }
    return out.str();
}

std::string DecisionTrace::toJson(int indent) const {
    using nlohmann::ordered_json;
    ordered_json j;
    ordered_json rows = ordered_json::array();
    for (const auto& r : pi) {
        ordered_json row;
        row["id"] = r.referenceId;
        if (!r.place.empty() && r.place != r.referenceId)
            row["place"] = r.place;
        row["N%"] = r.nPercent;
        for (int i = 0; i < 3; ++i)
            row[kRhoNames[i]] = r.available[i] ? ordered_json(r.rho[i]) : ordered_json(nullptr);
        for (int i = 0; i < 3; ++i)
            row[kTauNames[i]] = r.available[i] ? ordered_json(r.tau[i]) : ordered_json(nullptr);
        row["Gc"] = r.gc;
        if (r.matches > 0 || r.testKeypoints > 0) {
            row["matches"] = r.matches;
            row["test_keypoints"] = r.testKeypoints;
        }
        rows.push_back(row);
    }
    j["variant"] = variant.name;
    j["pi"] = rows;
    j["candidate"] = candidate ? ordered_json(pi[*candidate].referenceId) : ordered_json(nullptr);
    j["G_cand"] = candidate ? ordered_json(gCand) : ordered_json(nullptr);
    ordered_json delta_ids = ordered_json::array();
    for (std::size_t r : delta)
        delta_ids.push_back(pi[r].referenceId);
    j["delta"] = delta_ids;
    j["xi"] = ordered_json::array({numberOrNull(xi.nPercent), numberOrNull(xi.rho[0]),
                                   numberOrNull(xi.rho[1]), numberOrNull(xi.rho[2]),
                                   numberOrNull(xi.tau[0]), numberOrNull(xi.tau[1]),
                                   numberOrNull(xi.tau[2])});
    j["t_rank"] = numberOrNull(std::isnan(tRankRho) ? tRankRho : tRank());
    j["t_rank_rho"] = numberOrNull(tRankRho);
    j["t_rank_tau"] = numberOrNull(tRankTau);
    j["D_t"] = numberOrNull(dT);
    j["D_min"] = dMinUsed;
    j["ambiguous"] = ambiguous;
    j["decision"] = toString(decision);
    j["match"] = match() ? ordered_json(match()->referenceId) : ordered_json(nullptr);
    if (match() && !match()->place.empty())
        j["match_place"] = match()->place;
    j["explanation"] = explanation();
    if (!notes.empty())
        j["notes"] = notes;
    return j.dump(indent, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

}  // namespace srs
