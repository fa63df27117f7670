#pragma once
// Parameters of the thesis's evaluation (chapter 7) and of the bag-of-words peer.
#include "srs/parameters/field_visitor.hpp"

namespace srs {

struct EvaluationParameters {
    int iterations = 20;          ///< N_iter (sec 7.2); run k uses seed k
    int bowVocabularySize = 200;  ///< k-means words
    int bowKmeansIterations = 20;
    double bowScoreThreshold = 0.8;  ///< accept the best tf-idf cosine above this (docs/results.md)
};

void describe(EvaluationParameters& p, FieldVisitor& v);

}  // namespace srs
