#include "app/crowd.hpp"

#include "skin/bounds.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace glskin::app {

namespace {

// `value` as a whole number in [1, most] into `out`; else "OPTION: expected a count from 1 to MOST, got ...".
std::string parse_count(const std::string& option, const std::string& value, long most, int& out) {
  char* end = nullptr;
  const long n = std::strtol(value.c_str(), &end, 10);
  if (value.empty() || *end != '\0' || n < 1 || n > most)
    return option + ": expected a count from 1 to " + std::to_string(most) + ", got '" + value + "'";
  out = static_cast<int>(n);
  return "";
}

}  // namespace

std::string parse_crowd_option(const std::string& option, const std::string& value, CrowdOptions& options) {
  char* end = nullptr;
  if (option == "--crowd") return parse_count(option, value, 100000, options.count);
  if (option == "--crowd-spacing") {
    const float s = std::strtof(value.c_str(), &end);
    if (value.empty() || *end != '\0' || !(s > 0.0f) || !std::isfinite(s))
      return "--crowd-spacing: expected a positive distance, got '" + value + "'";
    options.spacing = s;
    return "";
  }
  if (option == "--crowd-animations") {
    if (value != "all" && value != "first")
      return "--crowd-animations: expected all or first, got '" + value + "'";
    options.all_animations = value == "all";
    return "";
  }
  if (option == "--threads") return parse_count(option, value, 256, options.threads);
  return "unknown crowd option '" + option + "'";
}

Crowd::Crowd(const scene::Asset& asset, int scene, const CrowdOptions& options)
    : asset_(asset), scene_(scene) {
  const int count = std::max(1, options.count);
  const int animations = static_cast<int>(asset.animations.size());
  skin::animated_bounds(asset, scene, animations > 0 ? 0 : -1, 8, model_min_, model_max_);
  float spacing = options.spacing;
  if (!(spacing > 0.0f))
    spacing = 1.5f * std::max({model_max_.x - model_min_.x, model_max_.z - model_min_.z, 1e-3f});
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(count))));
  for (size_t s = 0; s <= asset.skins.size(); ++s) {
    skin_begin_.push_back(joints_per_instance_);
    if (s < asset.skins.size()) joints_per_instance_ += static_cast<int>(asset.skins[s].joints.size());
  }
  for (int i = 0; i < count; ++i) {
    evaluators_.push_back(std::make_unique<anim::Evaluator>(asset));
    evaluators_.back()->restrict_world(anim::render_nodes(asset));  // only palettes are read
    const int a = animations == 0 ? -1 : (options.all_animations ? i % animations : 0);
    animation_.push_back(a);
    // Offsets spread by the golden ratio, so neighbours are never in step.
    const float duration = a >= 0 ? asset.animations[static_cast<size_t>(a)].duration : 0.0f;
    time_offset_.push_back(duration * std::fmod(0.6180339887f * static_cast<float>(i), 1.0f));
    // A grid on the XZ plane centred on the origin.
    const float x = (static_cast<float>(i % side) - 0.5f * static_cast<float>(side - 1)) * spacing;
    const float z = (static_cast<float>(i / side) - 0.5f * static_cast<float>(side - 1)) * spacing;
    offsets_.emplace_back(x, 0.0f, z);
  }
  palettes_.assign(static_cast<size_t>(count) * static_cast<size_t>(joints_per_instance_), glm::mat4(1.0f));

  const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
  const int threads =
      std::clamp(options.threads > 0 ? options.threads : static_cast<int>(hardware), 1, count);
  for (int k = 1; k < threads; ++k) workers_.emplace_back(&Crowd::worker, this, k);
}

Crowd::~Crowd() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  start_.notify_all();
  for (std::thread& t : workers_) t.join();
}

std::string Crowd::upload(gpu::Renderer& renderer) {
  return renderer.upload_crowd(palettes_);
}

std::string Crowd::draw(gpu::Renderer& renderer, const gpu::Camera& camera,
                        const gpu::RenderOptions& options) {
  return renderer.draw_crowd(asset_, scene_, pose(0), instances(), joints_per_instance_, skin_begin_, camera,
                             options);
}

void Crowd::bounds(glm::vec3& min_out, glm::vec3& max_out) const {
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const glm::vec3& o : offsets_) {
    lo = glm::min(lo, o);
    hi = glm::max(hi, o);
  }
  min_out = model_min_ + lo;
  max_out = model_max_ + hi;
}

void Crowd::run_range(int begin, int end) {
  for (int i = begin; i < end; ++i) {
    const int a = animation_[static_cast<size_t>(i)];
    const float duration = a >= 0 ? asset_.animations[static_cast<size_t>(a)].duration : 0.0f;
    float t = time_ + time_offset_[static_cast<size_t>(i)];
    if (duration > 0.0f) t = std::fmod(t, duration);
    const anim::Pose& pose = evaluators_[static_cast<size_t>(i)]->evaluate(a, t);
    glm::mat4* out = palettes_.data() + static_cast<size_t>(i) * static_cast<size_t>(joints_per_instance_);
    const glm::vec3 offset = offsets_[static_cast<size_t>(i)];
    for (size_t s = 0; s < pose.palettes.size(); ++s) {
      for (const glm::mat4& m : pose.palettes[s]) {
        *out = m;
        (*out)[3] += glm::vec4(offset, 0.0f);  // T(offset) × m for an affine m
        ++out;
      }
    }
  }
}

void Crowd::worker(int index) {
  unsigned seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
    }
    const int slices = threads();
    const int n = instances();
    run_range(n * index / slices, n * (index + 1) / slices);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      --pending_;
    }
    done_.notify_one();
  }
}

void Crowd::evaluate(float time) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    time_ = time;
    pending_ = static_cast<int>(workers_.size());
    ++generation_;
  }
  start_.notify_all();
  run_range(0, instances() / threads());
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [&] { return pending_ == 0; });
}

}  // namespace glskin::app
