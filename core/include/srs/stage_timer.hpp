#pragma once
// Wall-clock time per stage, accumulated into a result's timing map.
#include <chrono>
#include <map>
#include <string>

namespace srs {

/// Wall-clock milliseconds since `start`.
[[nodiscard]] inline double millisecondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

class StageTimer {
  public:
    explicit StageTimer(std::map<std::string, double>& out) : out_(out) {}
    /// Adds the time since construction or the previous lap to `stage` (milliseconds).
    void lap(const std::string& stage) {
        const auto now = std::chrono::steady_clock::now();
        out_[stage] += std::chrono::duration<double, std::milli>(now - last_).count();
        last_ = now;
    }

  private:
    std::map<std::string, double>& out_;
    std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace srs
