#pragma once
// Command-line option checks in the program's own words ("--jobs: must be at least 1, got 0"),
// for CLI11, which reports a failed check as "OPTION: MESSAGE".
#include <CLI/CLI.hpp>

#include <limits>
#include <string>
#include <vector>

namespace aeroform::cli {

/// A finite number in [min, max]: "must be a finite number, got nan", "must be from 0 to 9, got 12".
CLI::Validator NumberIn(double min, double max);
/// A finite number.
CLI::Validator FiniteNumber();
/// A finite number above 0: "must be > 0, got -1".
CLI::Validator PositiveNumber();
/// A whole number of at least `min`: "must be at least 1, got 0", "must be a whole number, got 1.5".
CLI::Validator WholeNumberAtLeast(long long min, long long max = std::numeric_limits<int>::max());

/// One of `names`: "must be one of gost2004, exponential, constant; got 'msis'".
CLI::Validator OneOf(std::vector<std::string> names);

/// The subcommand names of `app`, for "unknown command" (CLI11 would say "A subcommand is required").
std::string UnknownCommand(const CLI::App& app, int argc, char** argv);

/// How the program reports a command line it cannot take: "aeroform run: --jobs: must be at least
/// 1, got 0", with CLI11's hint to --help for the errors that are not about one option's value.
std::string FailureMessage(const CLI::App* app, const CLI::Error& error);

}  // namespace aeroform::cli
