// srs params [--params p.json] [--list]: prints the parameters (thesis defaults
// overridden by a file) as JSON, or every key with its range and meaning.
#include <iostream>
#include <memory>

#include "cli_common.hpp"
#include "command_registry.hpp"

namespace srs::cli {
namespace {

void setupParams(CLI::App& app) {
    auto file = std::make_shared<std::string>();
    auto list = std::make_shared<bool>(false);
    auto* sub = app.add_subcommand(
        "params",
        "Print the parameters as JSON (thesis defaults, or a file checked and "
        "completed), or --list every key with default, allowed range and meaning.");
    sub->add_option("--params", *file, "parameters JSON to check and complete");
    sub->add_flag("--list", *list, "list every key, its default, its range and its meaning");
    sub->callback([file, list] {
        if (*list)
            std::cout << describeParameters();
        else
            std::cout << toJson(parametersFromOption(*file)) << '\n';
    });
}

const bool registered = registerCommand("params", setupParams);

}  // namespace
}  // namespace srs::cli
