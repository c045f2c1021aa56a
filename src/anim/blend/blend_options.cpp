#include "anim/blend/blend_options.hpp"

#include "anim/blend/mask.hpp"

#include <charconv>
#include <cmath>

namespace glskin::anim {

namespace {

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  size_t begin = 0;
  for (;;) {
    const size_t end = text.find(separator, begin);
    parts.push_back(text.substr(begin, end == std::string::npos ? std::string::npos : end - begin));
    if (end == std::string::npos) return parts;
    begin = end + 1;
  }
}

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return {};
  return s.substr(a, s.find_last_not_of(" \t") - a + 1);
}

bool parse_number(const std::string& text, float& value) {
  const std::string t = trim(text);
  if (t.empty()) return false;
  const char* end = t.data() + t.size();
  const auto [ptr, ec] = std::from_chars(t.data(), end, value);
  return ec == std::errc() && ptr == end && std::isfinite(value);
}

std::string quoted(const std::string& option, const std::string& text) {
  return option + " '" + text + "': ";
}

// "CLIP:W" split at the last ':' so that a clip name may hold colons of its own.
std::string parse_clip_weight(const scene::Asset& asset, const std::string& option, const std::string& whole,
                              const std::string& item, ClipWeight& out) {
  const size_t colon = item.rfind(':');
  if (colon == std::string::npos) return quoted(option, whole) + "'" + item + "' needs CLIP:WEIGHT";
  if (std::string e = find_clip(asset, trim(item.substr(0, colon)), out.clip); !e.empty())
    return quoted(option, whole) + e;
  const std::string w = item.substr(colon + 1);
  if (!parse_number(w, out.weight) || out.weight < 0.0f)
    return quoted(option, whole) + "weight '" + w + "' is not a number >= 0";
  return {};
}

}  // namespace

std::string find_clip(const scene::Asset& asset, const std::string& text, int& clip) {
  const int count = static_cast<int>(asset.animations.size());
  for (int a = 0; a < count; ++a)
    if (asset.animations[a].name == text) {
      clip = a;
      return {};
    }
  int index = -1;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, index);
  if (!text.empty() && ec == std::errc() && ptr == end && index >= 0 && index < count) {
    clip = index;
    return {};
  }
  if (count == 0) return "no animation '" + text + "': the file has no animations";
  std::string names;
  for (int a = 0; a < count && a < 12; ++a)
    names +=
        (a ? ", " : "") + (asset.animations[a].name.empty() ? std::to_string(a) : asset.animations[a].name);
  if (count > 12) names += ", ...";
  return "no animation '" + text + "' (there are " + std::to_string(count) + ": " + names + ")";
}

std::string parse_blend(const scene::Asset& asset, const std::string& text, std::vector<ClipWeight>& out,
                        bool& sync) {
  out.clear();
  sync = false;
  std::vector<std::string> items = split(text, ',');
  if (!items.empty() && trim(items.back()) == "sync") {
    sync = true;
    items.pop_back();
  }
  if (items.empty() || (items.size() == 1 && trim(items[0]).empty()))
    return quoted("--blend", text) + "expected CLIP:WEIGHT,CLIP:WEIGHT";
  float total = 0.0f;
  for (const std::string& item : items) {
    ClipWeight cw;
    if (std::string e = parse_clip_weight(asset, "--blend", text, item, cw); !e.empty()) return e;
    out.push_back(cw);
    total += cw.weight;
  }
  if (!(total > 0.0f)) return quoted("--blend", text) + "the weights sum to 0";
  return {};
}

std::string parse_crossfade(const scene::Asset& asset, const std::string& text, CrossFade& out) {
  std::vector<std::string> items = split(text, ',');
  out.sync = false;
  if (items.size() == 5 && trim(items[4]) == "sync") {
    out.sync = true;
    items.pop_back();
  }
  if (items.size() != 4) return quoted("--crossfade", text) + "expected FROM,TO,START,DURATION[,sync]";
  if (std::string e = find_clip(asset, trim(items[0]), out.from); !e.empty())
    return quoted("--crossfade", text) + e;
  if (std::string e = find_clip(asset, trim(items[1]), out.to); !e.empty())
    return quoted("--crossfade", text) + e;
  if (!parse_number(items[2], out.start))
    return quoted("--crossfade", text) + "START '" + items[2] + "' is not a time in seconds";
  if (!parse_number(items[3], out.duration) || out.duration < 0.0f)
    return quoted("--crossfade", text) + "DURATION '" + items[3] + "' is not a time >= 0 in seconds";
  return {};
}

std::string parse_additive(const scene::Asset& asset, const std::string& text, ClipWeight& out,
                           AdditiveReference& reference) {
  reference = AdditiveReference::FirstFrame;
  std::string item = text;
  const size_t colon = item.rfind(':');
  if (colon != std::string::npos) {
    const std::string last = trim(item.substr(colon + 1));
    if (last == "first" || last == "rest") {
      reference = last == "rest" ? AdditiveReference::RestPose : AdditiveReference::FirstFrame;
      item = item.substr(0, colon);
    }
  }
  return parse_clip_weight(asset, "--additive", text, item, out);
}

std::string parse_blend_options(const scene::Asset& asset, const BlendTexts& texts, int clip,
                                BlendOptions& out) {
  out = BlendOptions();
  out.clip = clip;
  if (!texts.blend.empty())
    if (std::string e = parse_blend(asset, texts.blend, out.blend, out.blend_sync); !e.empty()) return e;
  if (!texts.crossfade.empty()) {
    if (!texts.blend.empty()) return "--blend and --crossfade cannot be combined: give one of them";
    if (std::string e = parse_crossfade(asset, texts.crossfade, out.crossfade); !e.empty()) return e;
    out.has_crossfade = true;
  }
  if (!texts.additive.empty()) {
    if (std::string e = parse_additive(asset, texts.additive, out.additive, out.additive_reference);
        !e.empty())
      return e;
    out.has_additive = true;
  }
  if (!texts.mask.empty()) {
    out.mask_root = find_node(asset, texts.mask);
    if (out.mask_root < 0)
      return "--mask '" + texts.mask + "': no node named '" + texts.mask + "' (" +
             std::to_string(asset.nodes.size()) + " nodes)";
    if (!out.has_additive && out.blend.size() < 2)
      return "--mask '" + texts.mask +
             "': needs --additive or at least two --blend clips (the layer it restricts)";
  }
  out.root_motion = texts.root_motion;
  if (out.root_motion && out.clip < 0 && out.blend.empty() && !out.has_crossfade)
    return "--root-motion needs an animation (--animation, --blend or --crossfade)";
  return {};
}

}  // namespace glskin::anim
