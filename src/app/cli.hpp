// A small declarative command-line parser: each subcommand lists its options once, and the same list
// parses the arguments and prints --help. Errors are values (one line), never exits or exceptions.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace glskin::app {

struct OptionSpec {
  std::string name;        // without the dashes: "time"
  std::string value_name;  // "" for a flag, else what --help shows: "T"
  std::string help;
};

struct CommandSpec {
  std::string name;     // "render"
  std::string usage;    // "MODEL [options]"
  std::string summary;  // one line
  std::vector<OptionSpec> options;
  int min_positional = 0;
  int max_positional = 0;
};

class ParsedArgs {
 public:
  bool has(const std::string& name) const { return values_.count(name) != 0; }
  std::optional<std::string> value(const std::string& name) const;
  std::string value_or(const std::string& name, const std::string& fallback) const;
  const std::vector<std::string>& positional() const { return positional_; }
  bool help_requested() const { return help_; }

 private:
  friend std::string parse_args(const CommandSpec&, const std::vector<std::string>&, ParsedArgs&);
  std::map<std::string, std::string> values_;  // a flag maps to ""
  std::vector<std::string> positional_;
  bool help_ = false;
};

// Parses `args` (without the program and subcommand names) against `spec`. Accepts `--name VALUE`,
// `--name=VALUE` and `--` (everything after it is positional). Returns "" or the reason, e.g.
// "unknown option '--frame'"; a repeated option keeps its last value.
std::string parse_args(const CommandSpec& spec, const std::vector<std::string>& args, ParsedArgs& out);

// The text of `glskin NAME --help`.
std::string help_text(const CommandSpec& spec);

// Value parsers: each returns false when `text` is not entirely a valid value.
bool parse_int(const std::string& text, int& out);
bool parse_float(const std::string& text, float& out);                    // finite only
bool parse_float_list(const std::string& text, std::vector<float>& out);  // "1,2.5,3"
bool parse_size(const std::string& text, int& width, int& height);        // "640x480", each 1..16384
bool parse_rgb_hex(const std::string& text, uint32_t& rgb);  // "RRGGBB" (optional '#') → 0xRRGGBB

}  // namespace glskin::app
