// glskin view: the interactive viewer (src/viewer); this file only parses the command line.
#include "app/cli.hpp"
#include "app/commands.hpp"
#include "app/environment_option.hpp"
#include "app/model_options.hpp"
#include "viewer/blend_mixer.hpp"
#include "viewer/viewer.hpp"

#include <cstdio>
#include <string>

namespace glskin::app {
namespace {

const CommandSpec kSpec = {
    "view",
    "[MODEL] [options]",
    "Opens a glTF model in a window (GLFW, OpenGL 3.3 core, Dear ImGui): orbit/pan/zoom, play and scrub\n"
    "its animations, skeleton, joint picking, wireframe, normals, stats, screenshots (P). Press H in the\n"
    "window for the keys. Needs a display; 'glskin render' draws frames headless. Drop a file on the\n"
    "window to open it.",
    {
        {"animation", "INDEX|NAME", "animation to start with (default 0; 'none' = rest pose)"},
        {"joint", "NAME|NODE", "pick this joint at the start (its axes and TRS are shown)"},
        {"size", "WxH", "window size in pixels (default 1280x800)"},
        {"background", "RRGGBB", "background colour, sRGB hex (default 30343c, as render)"},
        {"camera", "N", "start looking through the file's camera N (C cycles; a drag returns to orbit)"},
        {"environment", "studio|none|FILE.hdr",
         "image-based lighting, as render (default studio; none = the constant ambient)"},
        {"skinning", "lbs|dqs",
         "start with linear blend or dual quaternion skinning (default lbs; D switches)"},
        {"demo", "NAME", "show a lecture demo instead of a model (see glskin demo --list)"},
        {"time", "T", "start paused at T seconds (as render --time)"},
        {"blend-weights", "W0,W1,...",
         "start in blend mode: clip i at weight Wi (normalized; as render --blend CLIP:W,...)"},
        {"ik-chain", "ROOT,TIP", "start with IK on the joint chain ROOT..TIP (as render --ik-chain)"},
        {"ik-target", "X,Y,Z", "the IK target, world space (as render --ik-target)"},
        {"exit-after-frames", "N", "render N frames, then exit 0 (scripting and tests)"},
        {"screenshot", "PATH",
         "write the last frame's back buffer to PATH before the swap (implies "
         "--exit-after-frames 1 unless given)"},
        {"no-ui", "", "no panel and no skeleton: the picture 'glskin render' makes"},
        {"then-open", "PATH", "after the first frame, open PATH as if it had been dropped (tests)"},
        {"keys", "KEYS",
         "after the first frame, press these keys: letters as on the keyboard, ' ' Space, "
         "'<' Left, '>' Right, '?' F1, '^' Home (tests)"},
        {"then-size", "WxH", "after the first frame, resize the window (tests)"},
        {"quiet", "", "print nothing but errors"},
        resource_root_option(),
    },
    0,
    1};

}  // namespace

int run_view(const Args& args) {
  ParsedArgs opt;
  if (std::string e = parse_args(kSpec, args, opt); !e.empty()) return fail_usage("view", e);
  if (opt.help_requested()) {
    std::printf("%s", help_text(kSpec).c_str());
    return 0;
  }
  viewer::ViewerOptions options;
  if (!opt.positional().empty()) options.model = opt.positional()[0];
  options.demo = opt.value_or("demo", "");
  if (!options.demo.empty() && !options.model.empty())
    return fail_usage("view", "give either MODEL or --demo NAME, not both");
  options.animation = opt.value_or("animation", "");
  options.joint = opt.value_or("joint", "");
  if (auto s = opt.value("size"); s && !parse_size(*s, options.width, options.height))
    return fail_usage("view", "--size " + *s + ": expected WxH, e.g. 1280x800 (1 to 16384 each)");
  if (auto s = opt.value("then-size"); s && !parse_size(*s, options.then_width, options.then_height))
    return fail_usage("view", "--then-size " + *s + ": expected WxH, e.g. 333x207");
  if (auto c = opt.value("background"); c && !parse_rgb_hex(*c, options.background))
    return fail_usage("view", "--background " + *c + ": expected a hex colour RRGGBB");
  if (auto c = opt.value("camera")) {
    if (c->empty() || c->size() > 6 || c->find_first_not_of("0123456789") != std::string::npos)
      return fail_usage("view", "--camera " + *c + ": expected a camera index 0, 1, ...");
    options.camera = std::stoi(*c);
  }
  if (auto k = opt.value("skinning"); k && !gpu::parse_skinning(*k, options.skinning))
    return fail_usage("view", "--skinning " + *k + ": expected lbs or dqs");
  if (auto t = opt.value("time")) {
    float time = 0.0f;
    if (!parse_float(*t, time)) return fail_usage("view", "--time " + *t + ": expected a time in seconds");
    options.time = time;
  }
  if (auto w = opt.value("blend-weights"); w && !viewer::parse_weights(*w, options.blend_weights))
    return fail_usage("view", "--blend-weights " + *w + ": expected weights W0,W1,... (numbers >= 0)");
  options.ik_chain = opt.value_or("ik-chain", "");
  if (auto t = opt.value("ik-target");
      t && (!parse_float_list(*t, options.ik_target) || options.ik_target.size() != 3))
    return fail_usage("view", "--ik-target " + *t + ": expected X,Y,Z");
  if (options.ik_chain.empty() != options.ik_target.empty())
    return fail_usage("view", "inverse kinematics needs both --ik-chain and --ik-target");
  if (auto n = opt.value("exit-after-frames");
      n && (!parse_int(*n, options.exit_after_frames) || options.exit_after_frames < 1))
    return fail_usage("view", "--exit-after-frames " + *n + ": expected a frame count of 1 or more");
  options.screenshot = opt.value_or("screenshot", "");
  if (!options.screenshot.empty() && options.exit_after_frames == 0) options.exit_after_frames = 1;
  options.then_open = opt.value_or("then-open", "");
  options.keys = opt.value_or("keys", "");
  options.no_ui = opt.has("no-ui");
  options.quiet = opt.has("quiet");
  options.resource_root = opt.value_or("resource-root", "");
  if (std::string e = environment_from_option(opt.value_or("environment", "studio"), options.environment);
      !e.empty())
    return fail_usage("view", "--environment " + e);
  return viewer::run_viewer(options);
}

}  // namespace glskin::app
