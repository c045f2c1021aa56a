// glskin compare: how far apart two images are, and whether that is within a tolerance.
#include "app/cli.hpp"
#include "app/commands.hpp"
#include "image/compare.hpp"
#include "image/png_io.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

namespace glskin::app {
namespace {

const CommandSpec kSpec = {
    "compare",
    "A.png B.png [options]",
    "Compares two images of the same size and prints the max channel difference, the mean absolute\n"
    "difference, the PSNR and the fraction of pixels with a channel differing by more than --threshold.\n"
    "Exit 0 within tolerance, 1 over it (or different sizes), 2 on bad input. Default tolerance: identical.",
    {
        {"diff", "D.png", "write a diff image (|A-B| x 8) to D.png"},
        {"threshold", "N", "a pixel is 'over' when a channel differs by more than N (default 0)"},
        {"max-diff", "N", "fail when the max channel difference exceeds N (default 0)"},
        {"max-fraction", "F", "fail when more than F (0..1) of the pixels are over (default 0)"},
        {"min-psnr", "DB", "fail when the PSNR is below DB (default: not checked)"},
        {"overwrite", "", "replace D.png when it exists"},
    },
    2,
    2};

}  // namespace

int run_compare(const Args& args) {
  ParsedArgs opt;
  if (std::string e = parse_args(kSpec, args, opt); !e.empty()) return fail_usage("compare", e);
  if (opt.help_requested()) {
    std::printf("%s", help_text(kSpec).c_str());
    return 0;
  }
  int threshold = 0, max_diff = 0;
  float max_fraction = 0.0f, min_psnr = -1.0f;
  if (auto v = opt.value("threshold"); v && (!parse_int(*v, threshold) || threshold < 0 || threshold > 255))
    return fail_usage("compare", "--threshold " + *v + ": expected 0..255");
  if (auto v = opt.value("max-diff"); v && (!parse_int(*v, max_diff) || max_diff < 0 || max_diff > 255))
    return fail_usage("compare", "--max-diff " + *v + ": expected 0..255");
  if (auto v = opt.value("max-fraction");
      v && (!parse_float(*v, max_fraction) || max_fraction < 0 || max_fraction > 1))
    return fail_usage("compare", "--max-fraction " + *v + ": expected 0..1");
  if (auto v = opt.value("min-psnr"); v && (!parse_float(*v, min_psnr) || min_psnr < 0))
    return fail_usage("compare", "--min-psnr " + *v + ": expected a non-negative number of dB");
  const std::string diff_path = opt.value_or("diff", "");
  if (!diff_path.empty() && !opt.has("overwrite") && std::filesystem::exists(diff_path))
    return fail_usage("compare", diff_path + " exists (use --overwrite to replace it)");

  image::Image a, b;
  if (std::string e = image::read_png(opt.positional()[0], a); !e.empty()) return fail_usage("compare", e);
  if (std::string e = image::read_png(opt.positional()[1], b); !e.empty()) return fail_usage("compare", e);
  if (a.width != b.width || a.height != b.height) {
    std::printf("sizes differ: %dx%d vs %dx%d\n", a.width, a.height, b.width, b.height);
    return 1;
  }
  image::Metrics m;
  if (std::string e = image::compare(a, b, threshold, m); !e.empty()) return fail_usage("compare", e);
  if (!diff_path.empty())
    if (std::string e = image::write_png(diff_path, image::diff_image(a, b)); !e.empty())
      return fail_usage("compare", e);

  const bool over = m.max_channel_diff > max_diff || m.fraction_over_threshold > max_fraction ||
                    (min_psnr >= 0 && m.psnr_db < min_psnr);
  std::printf(
      "max channel diff %d, mean abs diff %.6f, PSNR %s dB, %.4f%% of pixels over %d (%ld of %d): %s\n",
      m.max_channel_diff, m.mean_abs_diff, std::isinf(m.psnr_db) ? "inf" : std::to_string(m.psnr_db).c_str(),
      100.0 * m.fraction_over_threshold, m.threshold, m.pixels_over, a.width * a.height,
      over ? "OVER tolerance" : "within tolerance");
  return over ? 1 : 0;
}

}  // namespace glskin::app
