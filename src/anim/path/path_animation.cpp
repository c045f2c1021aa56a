#include "anim/path/path_animation.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "anim/path/frames.hpp"

namespace glskin::anim::path {

PathAnimation::PathAnimation(math::Curve curve, float duration, math::VelocityCurve velocity,
                             int table_intervals)
    : table_(std::move(curve), table_intervals), duration_(duration), velocity_(velocity) {}

void PathAnimation::orient_by_frenet() {
  mode_ = OrientationMode::kFrenet;
}

void PathAnimation::orient_rotation_minimizing(const glm::vec3& initial_normal, int samples) {
  mode_ = OrientationMode::kRotationMinimizing;
  rmf_parameters_ = uniform_parameters(table_.curve(), samples);
  rmf_frames_ = rotation_minimizing_frames(table_.curve(), rmf_parameters_, initial_normal);
}

void PathAnimation::orient_towards(const glm::vec3& centre, const glm::vec3& up) {
  orient_towards([centre](float) { return centre; }, up);
}

void PathAnimation::orient_towards(std::function<glm::vec3(float)> centre_at_time, const glm::vec3& up) {
  mode_ = OrientationMode::kCentreOfInterest;
  centre_ = std::move(centre_at_time);
  up_ = up;
}

void PathAnimation::orient_by_keys(std::vector<float> times, std::vector<glm::quat> orientations) {
  mode_ = OrientationMode::kKeyframed;
  key_times_ = std::move(times);
  keys_ = math::SquadSpline(std::move(orientations));
}

float PathAnimation::parameter_at(float time) const {
  const float t = duration_ > 0.0f ? std::clamp(time / duration_, 0.0f, 1.0f) : 1.0f;
  return table_.parameter_at_time(t, velocity_);
}

Frame PathAnimation::rotation_minimizing_at(float u) const {
  const auto it = std::upper_bound(rmf_parameters_.begin(), rmf_parameters_.end(), u);
  const std::size_t k =
      it == rmf_parameters_.begin() ? 0 : static_cast<std::size_t>(it - rmf_parameters_.begin()) - 1;
  const math::Curve& c = table_.curve();
  return double_reflection_step(rmf_frames_[k], c.position(u), c.derivative(u));
}

Frame PathAnimation::frame_at(float time) const {
  const float u = parameter_at(time);
  const glm::vec3 position = table_.curve().position(u);
  switch (mode_) {
    case OrientationMode::kFrenet:
      return frenet_frame(table_.curve(), u);
    case OrientationMode::kRotationMinimizing:
      return rotation_minimizing_at(u);
    case OrientationMode::kCentreOfInterest: {
      Frame f;
      f.position = position;
      const glm::vec3 to_centre = centre_(time) - position;
      // local +Z: towards the point (along the path while the object is on the point itself).
      f.tangent = glm::length(to_centre) > 1e-6f ? glm::normalize(to_centre)
                                                 : glm::normalize(table_.curve().derivative(u));
      f.binormal = perpendicular_to(f.tangent, up_);  // local +Y: as close to up as possible
      f.normal = glm::cross(f.binormal, f.tangent);   // local +X completes the right-handed frame
      update_orientation(f);
      return f;
    }
    case OrientationMode::kKeyframed: {
      // Key index plus fraction within the key interval: the squad spline's parameter.
      float key_u = 0.0f;
      if (key_times_.empty()) {
        key_u = 0.0f;  // no keys given: the identity
      } else if (time >= key_times_.back()) {
        key_u = static_cast<float>(key_times_.size() - 1);
      } else if (time > key_times_.front()) {
        const auto k = static_cast<std::size_t>(std::upper_bound(key_times_.begin(), key_times_.end(), time) -
                                                key_times_.begin());
        key_u = static_cast<float>(k - 1) + (time - key_times_[k - 1]) / (key_times_[k] - key_times_[k - 1]);
      }
      return frame_from_orientation(position, keys_.evaluate(key_u));
    }
  }
  return Frame{};
}

std::vector<Frame> PathAnimation::sample_frames(int count) const {
  count = std::max(count, 2);
  std::vector<Frame> frames;
  frames.reserve(count);
  for (int i = 0; i < count; ++i)
    frames.push_back(frame_at(duration_ * static_cast<float>(i) / static_cast<float>(count - 1)));
  return frames;
}

}  // namespace glskin::anim::path
