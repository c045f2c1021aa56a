#include "app/shading_cli.hpp"

#include "app/environment_option.hpp"

#include <sstream>

namespace glskin::app {

std::vector<OptionSpec> shading_cli_options() {
  return {
      {"background", "RRGGBB|transparent",
       "background colour, sRGB hex (default 30343c), or transparent: straight-alpha RGBA PNGs"},
      {"light", "DX,DY,DZ[,I][;...]|none",
       "directional lights shining from direction (DX,DY,DZ) towards the origin with intensity I in lux "
       "(default 2.5), ';' between lights; none = no light of your own (default: one key light from "
       "-0.35,-0.6,-0.72 reversed, replaced by the file's lights when it has some)"},
      {"ambient", "I",
       "constant white ambient irradiance, as three.js's AmbientLight intensity (default 0.6 with "
       "--environment none, else 0: the environment lights the shadows)"},
      {"environment", "studio|none|FILE.hdr",
       "image-based lighting: the built-in neutral studio (default), none, or an equirectangular Radiance "
       "HDR (2:1, up to 4096x2048), prefiltered once per process"},
      {"file-lights", "on|off", "light the model with its KHR_lights_punctual lights (default on)"},
      {"exposure", "EV", "exposure in stops: linear colour x 2^EV before tone mapping (default 0)"},
      {"tone-mapping", "none|pbr-neutral|aces",
       "tone mapping: none (clamp), Khronos PBR Neutral, or ACES filmic as three.js (default none)"},
      {"debug-view", "NAME",
       "draw one shading input instead of the shaded colour: " + gpu::debug_view_names()},
  };
}

std::string parse_shading_cli(const ParsedArgs& opt, gpu::RenderOptions& options) {
  gpu::ShadingOptions& shading = options.shading;
  if (auto c = opt.value("background")) {
    if (*c == "transparent")
      options.transparent_background = true;
    else if (!parse_rgb_hex(*c, options.background))
      return "--background " + *c + ": expected a hex colour RRGGBB or transparent";
  }
  if (auto l = opt.value("light")) {
    shading.lights.clear();
    shading.default_key_light = false;
    if (*l != "none") {
      std::stringstream in(*l);
      std::string item;
      while (std::getline(in, item, ';')) {
        gpu::PunctualLight light;
        if (std::string e = gpu::parse_light(item, light); !e.empty()) return "--light " + item + ": " + e;
        shading.lights.push_back(light);
      }
      if (shading.lights.empty()) return "--light " + *l + ": expected DX,DY,DZ[,I] or none";
    }
  }
  const std::string environment = opt.value_or("environment", "studio");
  if (std::string e = environment_from_option(environment, shading.environment); !e.empty())
    return "--environment " + e;
  // The environment replaces the constant ambient term unless one is asked for.
  if (shading.environment) shading.ambient = 0.0f;
  if (auto a = opt.value("ambient")) {
    if (!parse_float(*a, shading.ambient) || shading.ambient < 0.0f)
      return "--ambient " + *a + ": expected a number >= 0";
  }
  if (auto f = opt.value("file-lights")) {
    if (*f != "on" && *f != "off") return "--file-lights " + *f + ": expected on or off";
    shading.file_lights = *f == "on";
  }
  if (auto e = opt.value("exposure")) {
    if (!parse_float(*e, shading.exposure_ev) || shading.exposure_ev < -64.0f || shading.exposure_ev > 64.0f)
      return "--exposure " + *e + ": expected a number of stops from -64 to 64";
  }
  if (auto t = opt.value("tone-mapping")) {
    if (std::string e = gpu::parse_tone_mapping(*t, shading.tone_mapping); !e.empty())
      return "--tone-mapping " + *t + ": " + e;
  }
  if (auto d = opt.value("debug-view")) {
    if (std::string e = gpu::parse_debug_view(*d, shading.debug_view); !e.empty())
      return "--debug-view " + *d + ": " + e;
  }
  return "";
}

}  // namespace glskin::app
