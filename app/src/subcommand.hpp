#pragma once
// How every graincal subcommand is wired: its options are bound while the command line is set up
// and filled in while it is parsed, after the add function has returned, so they live as long as
// the App (shared with the callback); the callback turns them into the process's exit code.

#include <CLI/CLI.hpp>

#include <functional>
#include <memory>
#include <string>

namespace graincal::cli {

template <class Options>
struct Subcommand {
    CLI::App* command;
    std::shared_ptr<Options> options;
};

template <class Options>
Subcommand<Options> addSubcommand(CLI::App& app, int& exitCode, const std::string& name,
                                  const std::string& description,
                                  std::function<int(const Options&)> run) {
    auto options = std::make_shared<Options>();
    auto* command = app.add_subcommand(name, description);
    command->callback([options, &exitCode, run = std::move(run)] { exitCode = run(*options); });
    return {command, options};
}

}  // namespace graincal::cli
