#pragma once
// Parameters of the shortlist index (beyond the thesis; docs/scale.md): a VLAD
// global descriptor per Scene cell picks the K references the thesis's full
// comparison runs on. Below `exhaustive_below` references, or with K = 0, every
// reference is compared, as in the thesis.
#include "srs/parameters/field_visitor.hpp"

namespace srs {

struct ShortlistParameters {
    int k = 32;                        ///< references compared in full (0: all, the thesis)
    int exhaustiveBelow = 1000;        ///< databases smaller than this are searched exhaustively
    int vocabularySize = 32;           ///< VLAD words (vector length = 64 × words)
    int kmeansIterations = 20;         ///< Lloyd iterations of the vocabulary
    int trainingDescriptors = 200000;  ///< at most this many descriptors train the vocabulary
};

void describe(ShortlistParameters& p, FieldVisitor& v);

}  // namespace srs
