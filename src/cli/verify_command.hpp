#pragma once
/// \file verify_command.hpp
/// `heddle verify ...`: the verification cases against closed forms (docs/verification.md).

#include <CLI/CLI.hpp>

namespace heddle::cli {

/// Registers `verify` and its subcommands on app; the chosen one stores its exit status in *status.
void add_verify_command(CLI::App& app, int* status);

}  // namespace heddle::cli
