#include "srs/parameters/evaluation_parameters.hpp"

namespace srs {

void describe(EvaluationParameters& p, FieldVisitor& v) {
    v.field("iterations", p.iterations, 1, 100000, "N_iter: decisions per test (sec 7.2)");
    v.field("bow_vocabulary_size", p.bowVocabularySize, 2, 1000000, "BoW vocabulary size");
    v.field("bow_kmeans_iterations", p.bowKmeansIterations, 1, 10000, "BoW k-means iterations");
    v.field("bow_score_threshold", p.bowScoreThreshold, 0.0, 1.0,
            "BoW: accept when the best cosine score is above this");
}

}  // namespace srs
