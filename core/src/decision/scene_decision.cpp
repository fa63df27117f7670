#include "srs/decision/scene_decision.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "srs/error.hpp"

namespace srs {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    if (n == 0)
        return kNaN;
    return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void checkRow(const MatchStatisticRow& row, std::size_t index) {
    auto bad = [&](const std::string& what) {
        throwBadInput("Π_s row " + std::to_string(index + 1) + " (" + row.referenceId +
                      "): " + what);
    };
    if (!std::isfinite(row.nPercent) || row.nPercent < 0.0 || row.nPercent > 100.0)
        bad("N% must be a number in [0, 100]");
    for (int i = 0; i < 3; ++i) {
        if (!std::isfinite(row.rho[i]) || std::abs(row.rho[i]) > 1.0)
            bad("Spearman rho must be a number in [-1, 1]");
        if (!std::isfinite(row.tau[i]) || std::abs(row.tau[i]) > 1.0)
            bad("Kendall tau must be a number in [-1, 1]");
    }
}

// Index of the largest value; ties keep the first row.
template <class Key>
std::size_t argmaxFirst(const std::vector<MatchStatisticRow>& pi, Key key) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < pi.size(); ++i) {
        if (key(pi[i]) > key(pi[best]))
            best = i;
    }
    return best;
}

// One rank column of Ξ_s (eq 6.17).
double thresholdEntry(const std::vector<MatchStatisticRow>& pi,
                      const std::vector<std::size_t>& delta, int dim, bool spearman, double tRank,
                      const DimensionMask& variantMask, ThresholdEntry& entry) {
    std::vector<double> above, all;
    for (std::size_t r : delta) {
        if (!activeDimensions(pi[r], variantMask)[dim])
            continue;
        const double value = spearman ? pi[r].rho[dim] : pi[r].tau[dim];
        all.push_back(value);
        if (value > tRank) {
            above.push_back(value);
            entry.above.push_back(r);
        }
    }
    if (above.empty()) {
        // The thesis is silent (SPEC §6.2): no entry is significant, so the
        // column's typical value among the best few matches stands in.
        entry.fallback = true;
        return median(all);
    }
    return median(above);
}

}  // namespace

DecisionTrace decideScene(std::vector<MatchStatisticRow> pi, const DecisionParameters& p,
                          const Variant& variant) {
    if (variant.rule == DecisionRule::BagOfWords)
        throwBadInput("variant \"" + variant.name +
                      "\" is decided by the bag-of-words peer, not from a Π_s table");
    DecisionTrace t;
    t.variant = variant;
    t.parameters = p;
    for (std::size_t i = 0; i < pi.size(); ++i) {
        checkRow(pi[i], i);
        pi[i].gc = configurationScore(pi[i].nPercent, pi[i].rho, pi[i].tau,
                                      activeDimensions(pi[i], variant.dimensions));  // eq 6.3
    }
    t.pi = std::move(pi);
    t.xi.nPercent = kNaN;
    t.xi.rho = {kNaN, kNaN, kNaN};
    t.xi.tau = {kNaN, kNaN, kNaN};
    t.dT = kNaN;
    t.tRankRho = t.tRankTau = t.medianRho = t.medianTau = kNaN;
    t.dMinUsed = p.dMin;
    if (t.pi.empty()) {
        t.decision = SceneDecision::Reject;
        return t;
    }
    const auto& pis = t.pi;

    if (variant.rule == DecisionRule::Simple) {
        // SimpSRS@p (sec 7.3): only N%test; accept iff N%cand > p.
        const std::size_t c = argmaxFirst(pis, [](const auto& r) { return r.nPercent; });
        t.candidate = c;
        t.gCand = pis[c].gc;
        t.decision =
            pis[c].nPercent > variant.simplePercent ? SceneDecision::Accept : SceneDecision::Reject;
        return t;
    }

    const std::size_t c = argmaxFirst(pis, [](const auto& r) { return r.gc; });  // eq 6.9
    t.candidate = c;
    t.gCand = pis[c].gc;

    // Δ_s (sec 6.2.2): N% > t_% and among the N_top largest G_c.
    for (std::size_t i = 0; i < pis.size(); ++i) {
        if (pis[i].nPercent > p.tPercent)
            t.percentPassed.push_back(i);
    }
    std::vector<std::size_t> byGc(pis.size());
    std::iota(byGc.begin(), byGc.end(), std::size_t{0});
    std::stable_sort(byGc.begin(), byGc.end(),
                     [&](std::size_t a, std::size_t b) { return pis[a].gc > pis[b].gc; });
    byGc.resize(std::min(byGc.size(), static_cast<std::size_t>(p.nTop)));
    t.topGc = byGc;
    for (std::size_t i : t.topGc) {
        if (pis[i].nPercent > p.tPercent)
            t.delta.push_back(i);
    }
    t.candidateInDelta = std::find(t.delta.begin(), t.delta.end(), c) != t.delta.end();

    if (t.delta.empty()) {
        // Ambiguous (sec 6.2.4): D_t = G_cand, D_min raised to D*_min.
        t.ambiguous = true;
        t.dT = t.gCand;
        t.dMinUsed = p.dMinAmbiguous;
    } else {
        // N%Ξ (eq 6.14)
        double maxPercent = 0.0;
        for (std::size_t r : t.delta)
            maxPercent = std::max(maxPercent, pis[r].nPercent);
        t.xi.nPercent = t.candidateInDelta ? pis[c].nPercent : maxPercent;
        // composite matrices Σ_ρΔ, Λ_τΔ (eq 6.15) over the active dimensions
        const DimensionMask active = activeDimensions(pis[c], variant.dimensions);
        std::vector<double> sigma, lambda;
        for (std::size_t r : t.delta) {
            const auto rowActive = activeDimensions(pis[r], variant.dimensions);
            for (int i = 0; i < 3; ++i) {
                if (!active[i] || !rowActive[i])
                    continue;
                sigma.push_back(pis[r].rho[i]);
                lambda.push_back(pis[r].tau[i]);
            }
        }
        t.medianRho = median(sigma);
        t.medianTau = median(lambda);
        // t_rank (eq 6.16); see TRankRule for why per-family is the default.
        if (p.tRankRule == TRankRule::PerFamily) {
            t.tRankRho = std::min(t.medianRho, p.tRankCap);
            t.tRankTau = std::min(t.medianTau, p.tRankCap);
        } else {
            t.tRankRho = t.tRankTau = std::min({t.medianRho, t.medianTau, p.tRankCap});
        }
        // Ξ_s rank entries (eq 6.17)
        for (int i = 0; i < 3; ++i) {
            t.rhoEntries[i].active = t.tauEntries[i].active = active[i];
            if (!active[i])
                continue;
            t.xi.rho[i] = thresholdEntry(pis, t.delta, i, true, t.tRankRho, variant.dimensions,
                                         t.rhoEntries[i]);
            t.xi.tau[i] = thresholdEntry(pis, t.delta, i, false, t.tRankTau, variant.dimensions,
                                         t.tauEntries[i]);
        }
        t.dT = configurationScore(t.xi.nPercent, t.xi.rho, t.xi.tau, active);  // eq 6.12-6.13
    }
    // D_f (eq 6.18); the equality matters (App. C.1).
    t.decision =
        (t.gCand >= t.dMinUsed && t.gCand >= t.dT) ? SceneDecision::Accept : SceneDecision::Reject;
    return t;
}

}  // namespace srs
