#pragma once
// How long a long task still needs, as the CLI's progress line and the studio's job
// runner say it: a linear extrapolation of the rate so far (issue 19: "a 10,000-test
// manifest gives no estimate").
#include <cstddef>
#include <optional>
#include <string>

namespace srs {

/// The seconds still needed at the rate so far, elapsed · (total − done) / done; nullopt
/// before one unit is done or before `minimumElapsed` seconds (too early to say), and 0
/// when all are done.
[[nodiscard]] std::optional<double> secondsLeft(std::size_t done, std::size_t total,
                                                double elapsedSeconds, double minimumElapsed = 2.0);

/// A duration in whole seconds: "7 s", "3 min 05 s", "2 h 07 min" (rounded to the second,
/// then to the minute past an hour).
[[nodiscard]] std::string durationText(double seconds);

/// "k/n", then, once secondsLeft says something, ", 1 min 10 s, about 2 min 20 s left".
[[nodiscard]] std::string progressText(std::size_t done, std::size_t total, double elapsedSeconds);

}  // namespace srs
