#pragma once
// Precision-recall over the candidate score, as the place-recognition field
// reports it: every (test, run) is one retrieval with a score; accepting all
// retrievals scoring >= θ, a true positive is a positive test whose candidate
// shows an expected place. AUC is the average precision.
#include <vector>

namespace srs {

struct Retrieval {
    double score = 0;               ///< G_cand, N%cand or the BoW cosine
    bool positive = false;          ///< the test has a matching reference
    bool candidateCorrect = false;  ///< the candidate shows an expected place
};

struct PrPoint {
    double threshold = 0, precision = 1, recall = 0;
};

struct PrCurve {
    std::vector<PrPoint> points;      ///< by decreasing threshold
    double averagePrecision = 0;      ///< Σ (R_k - R_{k-1}) P_k
    double recallAt100Precision = 0;  ///< the largest recall with precision 1
};

[[nodiscard]] PrCurve precisionRecall(std::vector<Retrieval> retrievals);

}  // namespace srs
