/// @file
/// @brief The subcommands of the `hfvc` command; each lives in cmd_<name>.cpp.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace hfvc::cli {

/// A subcommand registers its options on @p app and returns the action run when it is chosen;
/// the action returns the process exit status.
using CommandRunner = std::function<int()>;

CommandRunner add_solve_command(CLI::App& app);
CommandRunner add_example_command(CLI::App& app);
CommandRunner add_ft_read_command(CLI::App& app);
CommandRunner add_demo_command(CLI::App& app);

}  // namespace hfvc::cli
