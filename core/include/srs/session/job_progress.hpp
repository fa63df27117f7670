#pragma once
// How the application's long tasks (the controllers of srs/session) report progress
// and learn that they are cancelled, without knowing who runs them: the CLI's progress
// line or the studio's job runner (progress bar with Cancel).
#include <functional>
#include <string>

namespace srs {

/// Called before each unit of work with the units done so far, the total and what comes
/// next, and once with (total, total, "") at the end. `done` never decreases. Returning
/// false cancels: the task stops before the next unit and returns what it has.
using JobStep = std::function<bool(int done, int total, const std::string& what)>;

}  // namespace srs
