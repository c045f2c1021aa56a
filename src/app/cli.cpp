#include "app/cli.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace glskin::app {

std::optional<std::string> ParsedArgs::value(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::string ParsedArgs::value_or(const std::string& name, const std::string& fallback) const {
  auto it = values_.find(name);
  return it == values_.end() ? fallback : it->second;
}

std::string parse_args(const CommandSpec& spec, const std::vector<std::string>& args, ParsedArgs& out) {
  out = ParsedArgs{};
  bool only_positional = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (only_positional || arg.size() < 2 || arg.compare(0, 2, "--") != 0) {
      if (!only_positional && arg.size() > 1 && arg[0] == '-' && arg != "-h")
        return "unknown option '" + arg + "'";
      if (arg == "-h") {
        out.help_ = true;
        continue;
      }
      out.positional_.push_back(arg);
      continue;
    }
    if (arg == "--") {
      only_positional = true;
      continue;
    }
    std::string name = arg.substr(2);
    std::optional<std::string> inline_value;
    if (auto eq = name.find('='); eq != std::string::npos) {
      inline_value = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    if (name == "help") {
      out.help_ = true;
      continue;
    }
    const OptionSpec* option = nullptr;
    for (const OptionSpec& o : spec.options)
      if (o.name == name) option = &o;
    if (!option) return "unknown option '--" + name + "'";
    if (option->value_name.empty()) {
      if (inline_value) return "option '--" + name + "' takes no value";
      out.values_[name] = "";
    } else if (inline_value) {
      out.values_[name] = *inline_value;
    } else {
      if (i + 1 >= args.size()) return "option '--" + name + "' needs a value (" + option->value_name + ")";
      out.values_[name] = args[++i];
    }
  }
  if (out.help_) return {};
  const int count = static_cast<int>(out.positional_.size());
  if (count < spec.min_positional)
    return "missing argument (usage: glskin " + spec.name + " " + spec.usage + ")";
  if (count > spec.max_positional)
    return "unexpected argument '" + out.positional_[spec.max_positional] + "'";
  return {};
}

std::string help_text(const CommandSpec& spec) {
  std::ostringstream s;
  s << "usage: glskin " << spec.name << " " << spec.usage << "\n\n" << spec.summary << "\n";
  if (!spec.options.empty()) s << "\noptions:\n";
  for (const OptionSpec& o : spec.options) {
    std::string left = "  --" + o.name + (o.value_name.empty() ? "" : " " + o.value_name);
    if (left.size() < 28)
      left.resize(28, ' ');
    else
      left += "\n" + std::string(28, ' ');
    s << left << o.help << "\n";
  }
  s << "  --help                    this text\n";
  return s.str();
}

bool parse_int(const std::string& text, int& out) {
  if (text.empty()) return false;
  errno = 0;
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (errno != 0 || *end != '\0' || v < -2147483647L || v > 2147483647L) return false;
  out = static_cast<int>(v);
  return true;
}

bool parse_float(const std::string& text, float& out) {
  if (text.empty()) return false;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (errno != 0 || *end != '\0' || !std::isfinite(v) || std::fabs(v) > 3.0e38) return false;
  out = static_cast<float>(v);
  return true;
}

bool parse_float_list(const std::string& text, std::vector<float>& out) {
  out.clear();
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, ',')) {
    float v = 0.0f;
    if (!parse_float(item, v)) return false;
    out.push_back(v);
  }
  return !out.empty() && text.back() != ',';
}

bool parse_size(const std::string& text, int& width, int& height) {
  const auto x = text.find('x');
  if (x == std::string::npos) return false;
  int w = 0, h = 0;
  if (!parse_int(text.substr(0, x), w) || !parse_int(text.substr(x + 1), h)) return false;
  if (w < 1 || h < 1 || w > 16384 || h > 16384) return false;
  width = w;
  height = h;
  return true;
}

bool parse_rgb_hex(const std::string& text, uint32_t& rgb) {
  const std::string hex = !text.empty() && text[0] == '#' ? text.substr(1) : text;
  if (hex.size() != 6) return false;
  for (char c : hex)
    if (!std::isxdigit(static_cast<unsigned char>(c))) return false;
  rgb = static_cast<uint32_t>(std::strtoul(hex.c_str(), nullptr, 16));
  return true;
}

}  // namespace glskin::app
