#pragma once
// An object following a curve (lecture: path animation). Where it is: arc length plus a velocity curve,
// so its speed along the path is the velocity curve's, whatever the curve's parametrization. How it is
// turned: one of four orientation modes.
#include <functional>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "anim/path/frame.hpp"
#include "math/arc_length.hpp"
#include "math/curve.hpp"
#include "math/easing.hpp"
#include "math/quaternion.hpp"

namespace glskin::anim::path {

enum class OrientationMode {
  kFrenet,              // T, N, B from r', r'' (flips at inflections, undefined on straight pieces)
  kRotationMinimizing,  // double reflection from an initial normal; no twist about the tangent
  kCentreOfInterest,    // +Z looks at a fixed or moving point, +Y towards an up vector
  kKeyframed,           // squad between orientation keys at given times
};

class PathAnimation {
 public:
  // time runs over [0, duration]; the object covers the whole curve. Starts in Frenet mode.
  PathAnimation(math::Curve curve, float duration,
                math::VelocityCurve velocity = math::VelocityCurve(0.0f, 1.0f), int table_intervals = 128);

  void orient_by_frenet();
  // RMF tabulated at `samples` equal parameter steps; frame_at() steps from the nearest sample before u.
  void orient_rotation_minimizing(const glm::vec3& initial_normal = {0.0f, 1.0f, 0.0f}, int samples = 1024);
  void orient_towards(const glm::vec3& centre, const glm::vec3& up = {0.0f, 1.0f, 0.0f});
  void orient_towards(std::function<glm::vec3(float time)> centre_at_time,
                      const glm::vec3& up = {0.0f, 1.0f, 0.0f});
  // times ascending (same count as orientations, at least one); key i holds at times[i]. Between keys the
  // squad spline runs at unit spacing per key interval, so it is C1 in time only for equally spaced times.
  void orient_by_keys(std::vector<float> times, std::vector<glm::quat> orientations);

  OrientationMode mode() const { return mode_; }
  float duration() const { return duration_; }
  const math::ArcLengthTable& arc_length() const { return table_; }

  // The curve parameter u reached at time: u(V(time / duration) · L).
  float parameter_at(float time) const;
  Frame frame_at(float time) const;
  // count >= 2 frames at equal time steps from 0 to duration.
  std::vector<Frame> sample_frames(int count) const;

 private:
  Frame rotation_minimizing_at(float u) const;

  math::ArcLengthTable table_;
  float duration_;
  math::VelocityCurve velocity_;
  OrientationMode mode_ = OrientationMode::kFrenet;
  std::vector<float> rmf_parameters_;
  std::vector<Frame> rmf_frames_;
  std::function<glm::vec3(float)> centre_;
  glm::vec3 up_{0.0f, 1.0f, 0.0f};
  std::vector<float> key_times_;
  math::SquadSpline keys_{std::vector<glm::quat>{glm::quat(1.0f, 0.0f, 0.0f, 0.0f)}};
};

}  // namespace glskin::anim::path
