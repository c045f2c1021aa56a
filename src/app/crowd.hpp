// A crowd: N instances of one asset on a grid, each playing at its own time offset, evaluated on a
// thread pool, with every instance's joint palettes in one array (instance-major) for an instanced draw.
#pragma once

#include "anim/evaluator.hpp"
#include "gpu/camera.hpp"
#include "gpu/renderer.hpp"
#include "scene/asset.hpp"

#include <glm/glm.hpp>

#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace glskin::app {

// For `glskin render MODEL --crowd N [--crowd-spacing S] [--crowd-animations all]`, per frame:
//   Crowd crowd(asset, scene, options);                      // once (allocates, starts the threads)
//   gpu::frame_bounds over crowd.bounds(...);                // once, for the camera
//   crowd.evaluate(t); crowd.upload(renderer); crowd.draw(renderer, camera, render_options);  // every frame
// then read renderer.framebuffer() as for a single model.

struct CrowdOptions {
  int count = 1;
  float spacing = 0.0f;         // grid step in metres; 0 = 1.5 × the model's larger horizontal extent
  bool all_animations = false;  // instance i plays animation i mod count (else animation 0)
  int threads = 0;              // 0 = std::thread::hardware_concurrency()
};

// "--crowd N", "--crowd-spacing S", "--crowd-animations all|first", "--threads N": parses one option's value
// into `options`; returns "" or the reason ("--crowd: expected a count from 1 to 100000, got 'x'").
std::string parse_crowd_option(const std::string& option, const std::string& value, CrowdOptions& options);

class Crowd {
 public:
  // The asset must have had scene::compute_hierarchy run and must outlive the crowd. Allocates all
  // evaluators, palettes and threads here; evaluate() allocates nothing.
  Crowd(const scene::Asset& asset, int scene, const CrowdOptions& options);
  ~Crowd();
  Crowd(const Crowd&) = delete;
  Crowd& operator=(const Crowd&) = delete;

  // Every instance at time + offset(i), looped over its clip, on the pool; then palettes() holds
  // instance i's skins at [i * joints_per_instance() + skin_begin(s), ...), each palette matrix moved
  // by the instance's grid offset (T(offset) × palette: the translation column plus the offset).
  void evaluate(float time);

  // Uploads palettes() to `renderer` (which must hold this asset's upload): Renderer::upload_crowd.
  // Returns "" or the reason.
  std::string upload(gpu::Renderer& renderer);
  // Draws the crowd from what upload() wrote: Renderer::draw_crowd. Returns "" or the reason.
  std::string draw(gpu::Renderer& renderer, const gpu::Camera& camera, const gpu::RenderOptions& options);
  // The whole grid's bounds over the clip (the model's animated bounds spread over the offsets), for
  // gpu::frame_bounds.
  void bounds(glm::vec3& min_out, glm::vec3& max_out) const;

  int instances() const { return static_cast<int>(evaluators_.size()); }
  int joints_per_instance() const { return joints_per_instance_; }
  int skin_begin(int skin) const { return skin_begin_[static_cast<size_t>(skin)]; }
  const std::vector<glm::mat4>& palettes() const { return palettes_; }
  glm::vec3 offset(int instance) const { return offsets_[static_cast<size_t>(instance)]; }
  const anim::Pose& pose(int instance) const { return evaluators_[static_cast<size_t>(instance)]->pose(); }
  int threads() const { return static_cast<int>(workers_.size()) + 1; }

 private:
  void run_range(int begin, int end);
  void worker(int index);

  const scene::Asset& asset_;
  int scene_ = 0;
  glm::vec3 model_min_{-0.5f}, model_max_{0.5f};
  std::vector<std::unique_ptr<anim::Evaluator>> evaluators_;
  std::vector<int> animation_;
  std::vector<float> time_offset_;
  std::vector<glm::vec3> offsets_;
  std::vector<int> skin_begin_;
  int joints_per_instance_ = 0;
  std::vector<glm::mat4> palettes_;

  // The pool: the calling thread takes slice 0, worker k slice k + 1 (equal contiguous slices: the
  // instances cost the same). A generation counter starts a frame; `pending_` counts slices left.
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  unsigned generation_ = 0;
  int pending_ = 0;
  bool stop_ = false;
  float time_ = 0.0f;
};

}  // namespace glskin::app
