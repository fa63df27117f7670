#include "srs/session/time_left.hpp"

#include <cmath>
#include <cstdio>

namespace srs {

std::optional<double> secondsLeft(std::size_t done, std::size_t total, double elapsedSeconds,
                                  double minimumElapsed) {
    if (done >= total)
        return 0.0;
    if (done == 0 || !(elapsedSeconds >= minimumElapsed))
        return std::nullopt;
    return elapsedSeconds * static_cast<double>(total - done) / static_cast<double>(done);
}

std::string durationText(double seconds) {
    const long long s = std::isfinite(seconds) && seconds > 0 ? std::llround(seconds) : 0;
    char b[48];
    if (s < 60)
        std::snprintf(b, sizeof b, "%lld s", s);
    else if (s < 3600)
        std::snprintf(b, sizeof b, "%lld min %02lld s", s / 60, s % 60);
    else {
        const long long m = (s + 30) / 60;  // to the minute
        std::snprintf(b, sizeof b, "%lld h %02lld min", m / 60, m % 60);
    }
    return b;
}

std::string progressText(std::size_t done, std::size_t total, double elapsedSeconds) {
    std::string text = std::to_string(done) + "/" + std::to_string(total);
    const auto left = secondsLeft(done, total, elapsedSeconds);
    if (left && done < total)
        text += ", " + durationText(elapsedSeconds) + ", about " + durationText(*left) + " left";
    return text;
}

}  // namespace srs
