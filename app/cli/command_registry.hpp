#pragma once
// Subcommands of `srs` register themselves: one file per subcommand defines a
// setup function and a static registration, and main() builds the parser.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace srs::cli {

struct Command {
    std::string name;
    std::function<void(CLI::App& parent)> setup;  ///< adds the subcommand and its callback
};

/// Registers a subcommand; call from a namespace-scope static initialiser.
bool registerCommand(std::string name, std::function<void(CLI::App& parent)> setup);
std::vector<Command>& registeredCommands();

/// Exit codes of every subcommand.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;   ///< internal error
inline constexpr int kExitBadInput = 2;  ///< bad input: file, table, manifest, parameter

/// The exit code the running subcommand asked for (default kExitOk).
int& requestedExitCode();

}  // namespace srs::cli
