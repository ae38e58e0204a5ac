#pragma once
// The aeroform program as a function, for the executable and the command-line fuzzer.

namespace aeroform::cli {

/// Parses the command line and runs the subcommand; returns the exit code.
int Main(int argc, char** argv);

}  // namespace aeroform::cli
