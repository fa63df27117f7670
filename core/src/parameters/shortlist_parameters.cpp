#include "srs/parameters/shortlist_parameters.hpp"

namespace srs {

void describe(ShortlistParameters& p, FieldVisitor& v) {
    v.field("k", p.k, 0, 1000000,
            "references compared in full after the shortlist (0: every reference, the thesis)");
    v.field("exhaustive_below", p.exhaustiveBelow, 0, 100000000,
            "databases with fewer references are searched exhaustively (the thesis)");
    v.field("vocabulary_size", p.vocabularySize, 2, 4096, "VLAD words of the shortlist index");
    v.field("kmeans_iterations", p.kmeansIterations, 1, 10000,
            "k-means iterations of the shortlist vocabulary");
    v.field("training_descriptors", p.trainingDescriptors, 100, 100000000,
            "at most this many reference descriptors train the shortlist vocabulary");
}

}  // namespace srs
