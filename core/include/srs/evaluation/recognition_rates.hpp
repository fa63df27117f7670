#pragma once
// How a decision is judged and the thesis's recognition rates (sec 7.2, eq 7.1, 7.2),
// shared by `srs evaluate` and the studio's stepper so that both count alike.
#include <string>
#include <vector>

namespace srs {

/// One run's decision is correct when a positive test (it expects references) was
/// accepted with a reference of an expected place, or one of the expected references
/// itself; and when a negative test was rejected.
[[nodiscard]] bool runIsCorrect(bool positive, bool accepted, const std::string& matchedReference,
                                const std::string& matchedPlace,
                                const std::vector<std::string>& expectedReferences,
                                const std::vector<std::string>& expectedPlaces);

struct RecognitionRates {
    double pAcc = 0;      ///< percent of the positives' runs decided correctly (eq 7.1); NaN: none
    double pRej = 0;      ///< the same for the negatives (eq 7.1); NaN: none
    double pOverall = 0;  ///< over all tests' runs (eq 7.2); NaN: no test
};

/// From the correct runs of the positives and the negatives, each test run `runs` times.
[[nodiscard]] RecognitionRates recognitionRates(double correctPositiveRuns, int positives,
                                                double correctNegativeRuns, int negatives,
                                                int runs);

}  // namespace srs
