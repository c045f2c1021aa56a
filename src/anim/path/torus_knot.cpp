#include "anim/path/torus_knot.hpp"

#include <cmath>

#include <glm/gtc/constants.hpp>

namespace glskin::anim::path {

math::Curve torus_knot(int p, int q, float major_radius, float minor_radius) {
  const float fp = static_cast<float>(p), fq = static_cast<float>(q);
  const float big = major_radius, small = minor_radius;
  const float w = glm::two_pi<float>();  // dφ/du
  math::Curve c;
  c.position = [=](float u) {
    const float phi = w * u;
    const float rho = big + small * std::cos(fq * phi);
    return glm::vec3(rho * std::cos(fp * phi), small * std::sin(fq * phi), rho * std::sin(fp * phi));
  };
  c.derivative = [=](float u) {
    const float phi = w * u;
    const float rho = big + small * std::cos(fq * phi);
    const float drho = -small * fq * std::sin(fq * phi);
    const float cp = std::cos(fp * phi), sp = std::sin(fp * phi);
    return w *
           glm::vec3(drho * cp - fp * rho * sp, small * fq * std::cos(fq * phi), drho * sp + fp * rho * cp);
  };
  c.second_derivative = [=](float u) {
    const float phi = w * u;
    const float rho = big + small * std::cos(fq * phi);
    const float drho = -small * fq * std::sin(fq * phi);
    const float ddrho = -small * fq * fq * std::cos(fq * phi);
    const float cp = std::cos(fp * phi), sp = std::sin(fp * phi);
    return w * w *
           glm::vec3(ddrho * cp - 2.0f * fp * drho * sp - fp * fp * rho * cp,
                     -small * fq * fq * std::sin(fq * phi),
                     ddrho * sp + 2.0f * fp * drho * cp - fp * fp * rho * sp);
  };
  return c;
}

}  // namespace glskin::anim::path
