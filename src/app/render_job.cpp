#include "app/render_job.hpp"

#include "app/shading_cli.hpp"

#include "app/camera_option.hpp"
#include "app/model_options.hpp"
#include "app/pose_source.hpp"
#include "gpu/skinning.hpp"
#include "video/video_format.hpp"

#include <filesystem>

namespace glskin::app {
namespace {

CommandSpec make_spec() {
  CommandSpec spec = {
      "render",
      "MODEL [options]",
      "Renders a glTF model's animation headless (EGL or OSMesa, no display needed) into PNG frames and a\n"
      "contact sheet of them. Skinning runs in the vertex shader.",
      {
          {"animation", "INDEX|NAME", "animation to play (default 0; 'none' = rest pose)"},
          {"scene", "N", "scene to show (default: the file's default scene)"},
          {"time", "T", "render one frame at T seconds"},
          {"frames", "N", "render N frames, 1/fps apart, looping the clip (default: one loop)"},
          {"fps", "F", "frames per second of the clip's time (default 30)"},
          {"size", "WxH", "image size in pixels (default 512x512)"},
          {"backend", "B", "auto | egl | osmesa (default auto: EGL, else OSMesa)"},
          {"camera", "C",
           "auto (frame the whole animation), EX,EY,EZ,TX,TY,TZ,FOVY: eye, target, vertical "
           "field of view in degrees, +Y up, or N: the file's camera N, seen from (and moving with) the "
           "first node of the scene that uses it; without --size the image takes its aspect ratio"},
          {"orbit", "DEG[,ELEV]",
           "turntable: the camera turns DEG degrees about the vertical through its target over the frames "
           "(frame i of n at DEG * i / n), at its own height angle or ELEV degrees"},
          {"output", "PATTERN",
           "output files with a frame number, e.g. out/walk_%04d.png (default "
           "<output-dir>/<model>_%04d.png)"},
          {"output-dir", "DIR", "folder for the default output pattern (default out)"},
          {"no-contact-sheet", "", "do not write the contact sheet (<pattern>_sheet.png)"},
          {"clips", "all",
           "render every animation in turn: frames and a contact sheet per clip (<pattern> with the "
           "clip's name) and an overview sheet <pattern>_clips.png with a row per clip"},
          {"annotations", "FILE.json",
           "per frame: camera intrinsics/extrinsics (OpenCV and OpenGL), every joint's world position and "
           "pixel with a visibility flag, the skinned mesh's 2D bounding box"},
          {"depth", "",
           "per frame a 16-bit PNG of the depth in millimetres (<pattern> with depth_ before the number; "
           "0 = nothing drawn), pixel-aligned with the colour frame"},
          {"id-mask", "PATTERN",
           "per frame a 16-bit PNG of primitive ids, pixel-aligned with the colour frame (0 = background, "
           "id = 1 + draw index, single-sampled: see docs/annotations.md), e.g. out/mask_%04d.png, and the "
           "table of ids <pattern> with ids for the number, .json"},
          {"video", "FILE",
           "also (or, without --output, only) write the frames as a video at --fps: .mp4 (H.264, yuv420p), "
           ".webm (VP9), .gif (one palette per clip, dithered) or .png (APNG, lossless)"},
          {"crf", "N", "video quality, lower is better: H.264 0..51 (default 23), VP9 0..63 (default 31)"},
          {"overwrite", "", "replace output files that exist (default: refuse and exit 2)"},
          {"shard", "K/N",
           "render only frames i with i mod N = K (K from 0; default GLSKIN_SHARD/GLSKIN_SHARDS): N "
           "shards together write exactly the frames of one run (no contact sheet)"},
          {"quiet", "", "print nothing but errors"},
          {"timings", "",
           "print where the time goes: start-up (load, context, shader compile, first frame) and per frame "
           "(evaluate, skin upload, draw, MSAA resolve, read back, PNG encode, file write)"},
          {"no-pipeline", "",
           "draw, read back and write each frame in turn on one thread (default: read back through a ring "
           "of pixel buffers and write PNGs on a worker thread; the same files)"},
          {"skinning", "lbs|dqs", "linear blend (default) or dual-quaternion skinning in the vertex shader"},
          {"crowd", "N", "draw N instances on a grid, each at its own time offset (one palette buffer)"},
          {"crowd-spacing", "S", "grid step of the crowd (default 1.5 x the model's width)"},
          {"crowd-animations", "all|first", "crowd instances cycle through all animations (default: first)"},
          {"threads", "N", "threads evaluating the crowd (default: all cores)"},
      },
      1,
      1};
  for (OptionSpec& o : shading_cli_options()) spec.options.push_back(o);
  for (OptionSpec& o : pose_source_options()) spec.options.push_back(o);
  spec.options.push_back(resource_root_option());
  return spec;
}

}  // namespace

const CommandSpec& render_command_spec() {
  static const CommandSpec spec = make_spec();
  return spec;
}

std::string parse_render_job(const ParsedArgs& opt, bool read_environment, RenderJob& job) {
  job = RenderJob{};
  job.options = opt;
  job.model = opt.positional().at(0);
  job.load = load_options(opt);
  job.quiet = opt.has("quiet");
  job.timings = opt.has("timings");
  job.pipeline = !opt.has("no-pipeline");
  job.overwrite = opt.has("overwrite");
  job.contact_sheet = !opt.has("no-contact-sheet");
  job.animation = opt.value_or("animation", "");
  job.scene = opt.value_or("scene", "");
  job.time = opt.value_or("time", "");
  job.frames = opt.value_or("frames", "");
  job.fps = opt.value_or("fps", "");
  job.camera = opt.value_or("camera", "auto");

  if (auto o = opt.value("orbit")) {
    if (std::string e = parse_orbit(*o, job.orbit); !e.empty()) return e;
    if (is_file_camera(job.camera))
      return "--orbit turns the auto or an explicit camera, not the file's camera " + job.camera;
  }
  job.render.width = 512;
  job.render.height = 512;
  job.size_given = opt.has("size");
  if (auto s = opt.value("size"); s && !parse_size(*s, job.render.width, job.render.height))
    return "--size " + *s + ": expected WxH, e.g. 512x512 (1 to 16384 each)";
  if (auto b = opt.value("backend"); b && !context::parse_backend(*b, job.backend))
    return "--backend " + *b + ": expected auto, egl or osmesa";
  if (std::string e = parse_shading_cli(opt, job.render); !e.empty()) return e;
  if (auto k = opt.value("skinning"); k && !gpu::parse_skinning(*k, job.render.skinning))
    return "--skinning " + *k + ": expected lbs or dqs";

  job.crowd_mode = opt.has("crowd");
  for (const char* name : {"crowd", "crowd-spacing", "crowd-animations", "threads"})
    if (auto v = opt.value(name)) {
      if (!job.crowd_mode) return std::string("--") + name + " needs --crowd N";
      if (std::string e = parse_crowd_option(std::string("--") + name, *v, job.crowd); !e.empty()) return e;
    }
  if (job.crowd_mode && (blend_requested(opt) || opt.has("ik-chain")))
    return "--crowd plays plain clips: it cannot be combined with blending or IK options";

  if (read_environment) {
    if (std::string e = shard_from_flag_or_environment(opt.value("shard"), job.shard); !e.empty()) return e;
  } else if (auto s = opt.value("shard")) {
    if (std::string e = parse_shard(*s, job.shard); !e.empty()) return e;
  }

  if (auto c = opt.value("clips")) {
    if (*c != "all") return "--clips " + *c + ": expected all";
    if (opt.has("animation")) return "--clips all plays every animation: leave out --animation";
    if (opt.has("video")) return "--clips all writes sheets: make a video per clip with --animation";
    if (opt.has("annotations"))
      return "--clips all writes sheets: write annotations per clip with --animation";
    if (job.shard.active()) return "--clips all needs every frame of every clip: it cannot be sharded";
    if (blend_requested(opt)) return "--clips all plays the clips one by one: it cannot blend them";
    job.all_clips = true;
  }
  if (auto a = opt.value("annotations")) {
    if (a->empty()) return "--annotations: expected a file name";
    if (job.crowd_mode) return "--annotations describes one character: not with --crowd";
    job.annotations = *a;
  }
  job.depth = opt.has("depth");
  if (job.depth && opt.has("clips"))
    return "--clips all writes sheets: write depth per clip with --animation";
  if (auto m = opt.value("id-mask")) {
    if (job.crowd_mode) return "--id-mask draws one character's primitives: not with --crowd";
    if (opt.has("clips")) return "--clips all writes sheets: write id masks per clip with --animation";
    if (std::string e = job.id_mask.parse(*m); !e.empty()) return "--id-mask " + *m + ": " + e;
    job.id_mask_text = *m;
  }
  if (auto v = opt.value("video")) {
    job.video = *v;
    video::Format format;
    if (std::string e = video::format_from_path(job.video, format); !e.empty()) return e;
    if (job.shard.active())
      return "--video needs every frame: it cannot be sharded (shard PNG frames, or the jobs of a batch)";
    if (auto c = opt.value("crf")) {
      if (!video::format_has_crf(format))
        return "--crf: " + std::string(video::format_name(format)) + " has no quality setting";
      if (!parse_int(*c, job.crf) || job.crf < 0 || job.crf > video::max_crf(format))
        return "--crf " + *c + ": expected 0 to " + std::to_string(video::max_crf(format)) + " for " +
               video::format_name(format);
    }
    // The frames are the video's unless asked for as files too.
    job.png_frames = opt.has("output") || opt.has("output-dir");
  } else if (opt.has("crf")) {
    return "--crf needs --video";
  }
  if (auto f = opt.value("fps")) {
    float fps = 0.0f;
    if (parse_float(*f, fps) && fps > 0.0f) job.video_fps = fps;  // a bad value is frame_times' error
  }

  job.pattern_text = opt.value_or("output", (std::filesystem::path(opt.value_or("output-dir", "out")) /
                                             (model_stem(job.model) + "_%04d.png"))
                                                .string());
  return job.pattern.parse(job.pattern_text);
}

}  // namespace glskin::app
