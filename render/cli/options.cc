#include "render/cli/options.h"

#include <cmath>
#include <cstdlib>

#include "engine/core/number_text.h"

namespace aeroform::cli {
namespace {

// The number `text` spells, or an error message.
std::string ParseNumber(const std::string& text, double& value) {
  const char* begin = text.c_str();
  char* end = nullptr;
  value = std::strtod(begin, &end);
  if (text.empty() || end == begin || *end != '\0') return "must be a number, got '" + text + "'";
  if (!std::isfinite(value)) return "must be a finite number, got " + text;
  return "";
}

// A bound as a person writes it: 100000, not 1e+05.
std::string Plain(double v) {
  if (v == std::floor(v) && std::fabs(v) < 1e15) return std::to_string(static_cast<long long>(v));
  return FormatNumber(v);
}

}  // namespace

CLI::Validator OneOf(std::vector<std::string> names) {
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  return CLI::Validator(
      [names, list](std::string& text) {
        for (const std::string& n : names) {
          if (text == n) return std::string();
        }
        return "must be one of " + list + "; got '" + text + "'";
      },
      list);
}

std::string UnknownCommand(const CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return "";
  std::string names;
  for (const CLI::App* sub : app.get_subcommands({})) {
    if (sub->get_name() == argv[1]) return "";
    names += (names.empty() ? "" : ", ") + sub->get_name();
  }
  return std::string("aeroform: unknown command '") + argv[1] + "'; the commands are " + names + "\n";
}

CLI::Validator NumberIn(double min, double max) {
  return CLI::Validator(
      [min, max](std::string& text) {
        double v = 0;
        if (std::string e = ParseNumber(text, v); !e.empty()) return e;
        if (v < min || v > max) return "must be from " + Plain(min) + " to " + Plain(max) + ", got " + text;
        return std::string();
      },
      "NUMBER in [" + Plain(min) + ", " + Plain(max) + "]");
}

CLI::Validator FiniteNumber() {
  return CLI::Validator(
      [](std::string& text) {
        double v = 0;
        return ParseNumber(text, v);
      },
      "NUMBER");
}

CLI::Validator PositiveNumber() {
  return CLI::Validator(
      [](std::string& text) {
        double v = 0;
        if (std::string e = ParseNumber(text, v); !e.empty()) return e;
        return v > 0 ? std::string() : "must be > 0, got " + text;
      },
      "NUMBER > 0");
}

CLI::Validator WholeNumberAtLeast(long long min, long long max) {
  return CLI::Validator(
      [min, max](std::string& text) {
        double v = 0;
        if (std::string e = ParseNumber(text, v); !e.empty()) return e;
        if (v != std::floor(v)) return "must be a whole number, got " + text;
        if (v < static_cast<double>(min)) return "must be at least " + std::to_string(min) + ", got " + text;
        if (v > static_cast<double>(max)) return "must be at most " + std::to_string(max) + ", got " + text;
        // CLI11 converts integers from digits alone, and a check may not rewrite its text
        if (text.find_first_not_of("+-0123456789") != std::string::npos) {
          return "must be a whole number in digits, got " + text;
        }
        return std::string();
      },
      "INTEGER >= " + std::to_string(min));
}

std::string FailureMessage(const CLI::App* app, const CLI::Error& error) {
  std::string where = "aeroform";
  for (const CLI::App* sub : app->get_subcommands()) where += " " + sub->get_name();
  std::string text = where + ": " + error.what() + "\n";
  if (error.get_name() != "ValidationError") text += "Run with --help for more information.\n";
  return text;
}

}  // namespace aeroform::cli
