#include "srs/evaluation/recognition_rates.hpp"

#include <algorithm>
#include <limits>

namespace srs {

bool runIsCorrect(bool positive, bool accepted, const std::string& matchedReference,
                  const std::string& matchedPlace,
                  const std::vector<std::string>& expectedReferences,
                  const std::vector<std::string>& expectedPlaces) {
    if (!positive)
        return !accepted;
    if (!accepted)
        return false;
    const auto has = [](const std::vector<std::string>& v, const std::string& x) {
        return std::find(v.begin(), v.end(), x) != v.end();
    };
    return has(expectedPlaces, matchedPlace) || has(expectedReferences, matchedReference);
}

RecognitionRates recognitionRates(double correctPositiveRuns, int positives,
                                  double correctNegativeRuns, int negatives, int runs) {
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    const double r = std::max(runs, 1);
    RecognitionRates out;
    out.pAcc = positives ? 100.0 * correctPositiveRuns / (positives * r) : nan;  // eq 7.1
    out.pRej = negatives ? 100.0 * correctNegativeRuns / (negatives * r) : nan;
    // eq 7.2 as the mean of the two rates weighted by their test counts (so written, it
    // gives the figures srs evaluate has always printed, to the last bit)
    const int n = positives + negatives;
    out.pOverall =
        n ? ((positives ? out.pAcc * positives : 0.0) + (negatives ? out.pRej * negatives : 0.0)) /
                n
          : nan;
    return out;
}

}  // namespace srs
