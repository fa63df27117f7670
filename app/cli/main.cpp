// `srs`: the command line of the Scene Recognition Strategy workbench.
#include <algorithm>
#include <csignal>
#include <iostream>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "command_registry.hpp"
#include "srs/error.hpp"
#include "srs/version.hpp"

namespace srs::cli {

std::vector<Command>& registeredCommands() {
    static std::vector<Command> commands;
    return commands;
}

bool registerCommand(std::string name, std::function<void(CLI::App&)> setup) {
    registeredCommands().push_back({std::move(name), std::move(setup)});
    return true;
}

int& requestedExitCode() {
    static int code = kExitOk;
    return code;
}

}  // namespace srs::cli

int main(int argc, char** argv) {
#if defined(__GLIBC__)
    // Keep freed maps in the process: glibc returns every block over 128 kB to
    // the system, and each new frame-size map then pays ~200 page faults
    // (docs/saliency.md measured S_m 66 ms -> 13 ms with this).
    mallopt(M_MMAP_THRESHOLD, 256 << 20);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
    // A write past a file-size limit (ulimit -f) fails with EFBIG, which srs reports by
    // name, instead of killing the process half-way (SIGXFSZ's default).
    std::signal(SIGXFSZ, SIG_IGN);
    using namespace srs::cli;
    CLI::App app{"srs " + std::string(srs::kVersion) +
                 " - the Scene Recognition Strategy workbench (Teo, NUS): saliency, SURF in "
                 "H/S/V, ordinal depth from a sideways pair, the Global Configuration "
                 "Coefficient and the adaptive decision threshold.\n"
                 "Exit codes: 0 done, 2 bad input (the message names the file and the "
                 "problem), 1 internal error."};
    app.name("srs");  // usage lines say srs, not the path it was started from
    app.set_version_flag("--version", std::string(srs::kVersion));
    app.require_subcommand(1);
    auto& commands = registeredCommands();
    std::sort(commands.begin(), commands.end(),
              [](const Command& a, const Command& b) { return a.name < b.name; });
    for (const auto& c : commands)
        c.setup(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::RequiredError& e) {
        // `srs` alone or `srs frobnicate`: name the commands instead of CLI11's bare sentence
        if (app.get_subcommands().empty()) {
            std::string names;
            for (const auto& c : commands)
                names += (names.empty() ? "" : ", ") + c.name;
            const std::string given = argc > 1 ? std::string(argv[1]) : std::string();
            std::cerr << "srs: error: "
                      << (given.empty() ? "no command given" : "unknown command \"" + given + "\"")
                      << "; the commands are " << names << " (srs --help)\n";
            return kExitBadInput;
        }
        const int code = app.exit(e);
        return code == 0 ? 0 : kExitBadInput;
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : kExitBadInput;
    } catch (const srs::Error& e) {
        std::cerr << "srs: error: " << e.what() << '\n';
        return e.kind() == srs::ErrorKind::Internal ? kExitFailure : kExitBadInput;
    } catch (const std::exception& e) {
        std::cerr << "srs: internal error: " << e.what() << '\n';
        return kExitFailure;
    }
    return requestedExitCode();
}
