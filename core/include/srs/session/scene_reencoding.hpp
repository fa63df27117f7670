#pragma once
// Re-encoding a selection of a database's scenes from their frames with other
// parameters (a Qt-free controller: the studio's Database tab runs it on a worker and
// stores the result through its undo stack, so that a re-encode can be undone).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "srs/parameters.hpp"
#include "srs/scene/scene_cell.hpp"
#include "srs/session/job_progress.hpp"

namespace srs {

struct ReencodeSource {
    std::int64_t id = 0;
    std::string name;
    std::vector<std::filesystem::path> frames;  ///< f1[, f2], as the database records them
};

struct ReencodeResult {
    std::vector<std::int64_t> ids;  ///< the scenes encoded, in order (a prefix when cancelled)
    std::vector<SceneCell> cells;   ///< their new Scene cells
    std::string parametersJson;     ///< the parameters they were encoded with
    bool stopped = false;           ///< cancelled before the last scene
};

class SceneReencoder {
  public:
    /// `database` names the scenes' database in error messages.
    SceneReencoder(std::string database, const Parameters& parameters);
    /// Encodes each source's frames, reading them with the parameters' image limits.
    /// `step(done, total, name)` before each scene and (total, total, "") at the end;
    /// false cancels. Throws srs::Error naming the database and the scene whose frames
    /// cannot be read; nothing is written anywhere.
    [[nodiscard]] ReencodeResult run(const std::vector<ReencodeSource>& sources,
                                     const JobStep& step = {}) const;

  private:
    std::string database_;
    Parameters parameters_;
};

}  // namespace srs
