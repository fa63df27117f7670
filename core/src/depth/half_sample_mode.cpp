#include "srs/depth/half_sample_mode.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "srs/error.hpp"

namespace srs {

double halfSampleMode(std::span<const double> values) {
    if (values.empty())
        throwBadInput("half-sample mode: no values");
    for (std::size_t i = 0; i < values.size(); ++i)
        if (!std::isfinite(values[i]))
            throwBadInput("half-sample mode: value " + std::to_string(i) + " is not finite");
    std::vector<double> sorted(values.begin(), values.end());
    std::sort(sorted.begin(), sorted.end());

    std::size_t first = 0, count = sorted.size();
    while (count > 3) {
        const std::size_t window = (count + 1) / 2;  // ceil(n/2)
        // The median of the current sample, for the tie-break between windows.
        const double median =
            count % 2 == 1 ? sorted[first + count / 2]
                           : 0.5 * (sorted[first + count / 2 - 1] + sorted[first + count / 2]);
        std::size_t best = first;
        double bestWidth = sorted[first + window - 1] - sorted[first];
        double bestOffset = std::abs(0.5 * (sorted[first] + sorted[first + window - 1]) - median);
        for (std::size_t start = first + 1; start + window <= first + count; ++start) {
            const double width = sorted[start + window - 1] - sorted[start];
            const double offset =
                std::abs(0.5 * (sorted[start] + sorted[start + window - 1]) - median);
            if (width < bestWidth || (width == bestWidth && offset < bestOffset)) {
                best = start;
                bestWidth = width;
                bestOffset = offset;
            }
        }
        first = best;
        count = window;
    }
    const double* x = sorted.data() + first;
    if (count == 1)
        return x[0];
    if (count == 2)
        return 0.5 * (x[0] + x[1]);
    const double lower = x[1] - x[0], upper = x[2] - x[1];
    if (lower < upper)
        return 0.5 * (x[0] + x[1]);
    if (upper < lower)
        return 0.5 * (x[1] + x[2]);
    return x[1];
}

}  // namespace srs
