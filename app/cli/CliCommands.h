#pragma once

namespace qnav::cli {

/// Exit codes of docs/cli.md.
inline constexpr int kExitSuccess = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;

/// Parses the command line and runs the sub-command; returns the exit status.
int runCli(int argc, char** argv);

}  // namespace qnav::cli
