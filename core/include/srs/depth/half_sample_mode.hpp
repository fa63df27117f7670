#pragma once
// The mode of continuous 1-D values: the half-sample mode (HSM) of Bickel &
// Fruehwirth, "On a fast, robust estimator of the mode", CSDA 50 (2006).
// Used as each AHC cluster's "mode" (thesis sec 5.2.3).
#include <span>

namespace srs {

/// Half-sample mode: sort; while more than 3 values remain, keep the ceil(n/2)
/// consecutive values of smallest range (ties: the window whose centre is
/// nearest the current median, then the leftmost); then 1 value: itself;
/// 2: their mean; 3: the mean of the closer pair (the middle value on a tie).
/// If at least ceil(n/2) of the values are equal, that value is returned
/// exactly. Throws Error(BadInput) on an empty span or a value that is not finite.
[[nodiscard]] double halfSampleMode(std::span<const double> values);

}  // namespace srs
