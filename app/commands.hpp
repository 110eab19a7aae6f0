#pragma once
// Registration of every herdsim subcommand.
#include <CLI/CLI.hpp>

namespace herdsim::app {

/// Adds every subcommand to `app`; their callbacks store their result in `exit_code`.
void registerCommands(CLI::App& app, int& exit_code);

/// `herdsim label`: connected components of an image, or flocks among sheep positions.
void registerLabel(CLI::App& app, int& exit_code);

}  // namespace herdsim::app
