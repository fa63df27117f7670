#pragma once
// The demo reference database (a Qt-free controller; the studio builds it at first
// start and `srs-studio --demo` opens it): five scenes from the photos Debian's
// opencv-doc package installs (/usr/share/doc/opencv-doc/examples/data), and a test
// manifest over the same photos for the stepper, written beside the database.
#include <filesystem>

#include "srs/session/job_progress.hpp"

namespace srs {

class DemoDatabaseBuilder {
  public:
    /// `samples`: the opencv-doc data folder; `database`: the .srsdb to write.
    DemoDatabaseBuilder(std::filesystem::path samples, std::filesystem::path database);

    /// How many reference scenes the demo has.
    [[nodiscard]] static int sceneCount();
    /// The test manifest written beside a demo database: x.srsdb → x.tests.json.
    [[nodiscard]] static std::filesystem::path manifestPathFor(
        const std::filesystem::path& database);

    /// Encodes the demo scenes with the thesis's parameters into a ".part" file renamed
    /// at the end, so a cancelled or failed build leaves nothing at the path, then writes
    /// the manifest. `step(done, total, scene)` before each scene and (total, total, "")
    /// before the rename; false cancels. Returns false when cancelled. Throws srs::Error
    /// naming the file for a missing sample or an unwritable path.
    bool run(const JobStep& step = {}) const;

  private:
    std::filesystem::path samples_, database_;
};

}  // namespace srs
