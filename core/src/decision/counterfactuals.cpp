#include "srs/decision/counterfactuals.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "srs/decision/scene_decision.hpp"
#include "srs/error.hpp"

namespace srs {

DecisionParameters withParameter(DecisionParameters p, const std::string& key, double value) {
    if (key == "decision.d_min")
        p.dMin = value;
    else if (key == "decision.d_min_ambiguous")
        p.dMinAmbiguous = value;
    else if (key == "decision.t_percent")
        p.tPercent = value;
    else if (key == "decision.n_top")
        p.nTop = static_cast<int>(value);
    else if (key == "decision.t_rank_cap")
        p.tRankCap = value;
    else
        throwBadInput("counterfactuals: unknown decision parameter \"" + key + "\"");
    return p;
}

namespace {

struct Range {
    double lo, hi;
};

/// The candidate closest to `current` (ties: the smaller) whose decision differs.
void search(const DecisionTrace& t, const std::string& key, double current,
            const std::vector<double>& candidates, Range range, bool integer,
            std::vector<Counterfactual>& out) {
    Counterfactual c;
    c.parameter = key;
    c.current = current;
    std::vector<double> tried;
    for (const double b : candidates) {
        for (const double v : {b, std::nextafter(b, -1e300), std::nextafter(b, 1e300)}) {
            const double x = integer ? std::round(v) : v;
            if (std::isfinite(x) && x >= range.lo && x <= range.hi && x != current)
                tried.push_back(x);
        }
    }
    // nearest first; on one side of `current` by the values themselves (their
    // differences from it can round to the same double)
    std::sort(tried.begin(), tried.end(), [&](double a, double b) {
        const bool belowA = a < current, belowB = b < current;
        if (belowA == belowB)
            return belowA ? a > b : a < b;
        const double da = std::abs(a - current), db = std::abs(b - current);
        return da != db ? da < db : belowA;
    });
    tried.erase(std::unique(tried.begin(), tried.end()), tried.end());
    for (const double x : tried) {
        const DecisionTrace again =
            decideScene(t.pi, withParameter(t.parameters, key, x), t.variant);
        const std::string match = again.match() ? again.match()->referenceId : std::string();
        const std::string now = t.match() ? t.match()->referenceId : std::string();
        if (again.decision != t.decision || match != now) {
            c.flipAt = x;
            c.decisionAfter = again.decision;
            c.matchAfter = match;
            break;
        }
    }
    out.push_back(std::move(c));
}

}  // namespace

std::vector<Counterfactual> decisionCounterfactuals(const DecisionTrace& t) {
    std::vector<Counterfactual> out;
    if (t.pi.empty() || !t.candidate || t.variant.rule != DecisionRule::Srs)
        return out;
    const DecisionParameters& p = t.parameters;
    search(t, "decision.d_min", p.dMin, {t.gCand}, {0.0, 1.0}, false, out);
    search(t, "decision.d_min_ambiguous", p.dMinAmbiguous, {t.gCand}, {0.0, 1.0}, false, out);
    std::vector<double> percents;
    for (const auto& r : t.pi)
        percents.push_back(r.nPercent);
    search(t, "decision.t_percent", p.tPercent, percents, {0.0, 100.0}, false, out);
    std::vector<double> tops;
    for (std::size_t k = 1; k <= t.pi.size(); ++k)
        tops.push_back(static_cast<double>(k));
    search(t, "decision.n_top", p.nTop, tops, {1.0, 1e6}, true, out);
    std::vector<double> ranks;
    for (const auto& r : t.pi)
        for (int i = 0; i < 3; ++i) {
            ranks.push_back(r.rho[static_cast<std::size_t>(i)]);
            ranks.push_back(r.tau[static_cast<std::size_t>(i)]);
        }
    for (const double m : {t.medianRho, t.medianTau})
        if (std::isfinite(m))
            ranks.push_back(m);
    search(t, "decision.t_rank_cap", p.tRankCap, ranks, {-1.0, 1.0}, false, out);
    return out;
}

}  // namespace srs
