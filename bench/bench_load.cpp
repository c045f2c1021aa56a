// glTF load time: loads each file given on the command line `repeat` times (whole gltf::load: parse,
// validate, decode buffers and images) and prints ms per load and ms per MB of the file.
//   bench_load REPEAT FILE...
#include "gltf/load.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: bench_load REPEAT FILE...\n");
    return 2;
  }
  const int repeat = std::max(1, std::atoi(argv[1]));
  for (int f = 2; f < argc; ++f) {
    const double mb = static_cast<double>(std::filesystem::file_size(argv[f])) / (1024.0 * 1024.0);
    double best = 1e30;
    for (int r = 0; r < repeat; ++r) {
      glskin::scene::Asset asset;
      const auto start = std::chrono::steady_clock::now();
      const std::string error = glskin::gltf::load(argv[f], asset);
      const double ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      if (!error.empty()) {
        std::fprintf(stderr, "%s\n", error.c_str());
        return 1;
      }
      best = std::min(best, ms);  // the least disturbed run on a shared machine
    }
    std::printf("load %s mb %.3f ms %.3f ms_per_mb %.3f\n", argv[f], mb, best, best / mb);
  }
  return 0;
}
