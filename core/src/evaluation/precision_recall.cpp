#include "srs/evaluation/precision_recall.hpp"

#include <algorithm>

namespace srs {

PrCurve precisionRecall(std::vector<Retrieval> retrievals) {
    PrCurve curve;
    std::size_t positives = 0;
    for (const auto& r : retrievals)
        positives += r.positive ? 1 : 0;
    if (positives == 0)
        return curve;
    std::stable_sort(retrievals.begin(), retrievals.end(),
                     [](const Retrieval& a, const Retrieval& b) { return a.score > b.score; });
    std::size_t tp = 0, fp = 0;
    double previousRecall = 0;
    bool perfectSoFar = true;
    for (std::size_t i = 0; i < retrievals.size(); ++i) {
        const auto& r = retrievals[i];
        if (r.positive && r.candidateCorrect)
            ++tp;
        else
            ++fp;
        // equal scores are accepted together: evaluate at the end of a run of ties
        if (i + 1 < retrievals.size() && retrievals[i + 1].score == r.score)
            continue;
        const double precision = static_cast<double>(tp) / static_cast<double>(tp + fp);
        const double recall = static_cast<double>(tp) / static_cast<double>(positives);
        curve.averagePrecision += (recall - previousRecall) * precision;
        previousRecall = recall;
        if (fp > 0)
            perfectSoFar = false;
        if (perfectSoFar)
            curve.recallAt100Precision = recall;
        curve.points.push_back({r.score, precision, recall});
    }
    return curve;
}

}  // namespace srs
