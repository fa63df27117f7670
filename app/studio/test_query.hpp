#pragma once
// The Query tab's background work: a test scene encoded from its frames and queried
// against the open database as `srs query` does it (every reference, or the shortlist
// of a large database). Plain data, made off the GUI thread.
#include <QString>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "srs/parameters.hpp"
#include "srs/scene/explanation.hpp"
#include "srs/scene/scene_query.hpp"
#include "studio_database.hpp"

namespace srs::studio {

struct QueryOutcome {
    QString error;
    QString f1, f2;  ///< the test frames' paths
    cv::Mat testFrame;
    cv::Mat testFrame2;          ///< empty for a single-frame test
    std::string parametersJson;  ///< the Parameters of the encoding and the query
    QueryResult result;
    /// Per database scene, its comparison in result (-1: not compared, outside the
    /// shortlist of a large database).
    std::vector<int> comparisonOf;
    std::string search;  ///< how the references were chosen (DatabaseQuery::search)
    double encodeMs = 0;
    std::vector<std::string> warnings;  ///< the test encoder's (e.g. frames in the other order)
    /// Why it was decided so: findings and counterfactuals, as `srs query` has them.
    Explanation explanation;
};

/// Reads f1 (and f2) with the parameters' image limits, encodes them, queries
/// `database` and explains the decision (explainQuery); an error (a missing frame, frames of
/// different sizes) is in `error`.
[[nodiscard]] QueryOutcome queryTestScene(const StudioDatabase& database,
                                          const Parameters& parameters, const QString& f1,
                                          const QString& f2);

}  // namespace srs::studio
