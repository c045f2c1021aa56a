// The GL side of image-based lighting: the prefiltered specular mip chain and the BRDF table as
// textures, uploaded when the renderer first draws with an environment and kept while it stays the same
// (the viewer, the crowd and a batch draw many frames with one environment).
#pragma once

#include "gpu/environment.hpp"
#include "gpu/gl_api.hpp"

#include <memory>

namespace glskin::gpu {

class EnvironmentTextures {
 public:
  explicit EnvironmentTextures(const GlApi& gl) : gl_(gl) {}
  ~EnvironmentTextures();
  EnvironmentTextures(const EnvironmentTextures&) = delete;
  EnvironmentTextures& operator=(const EnvironmentTextures&) = delete;

  // Uploads `env` unless it is the one uploaded already (the pointer is kept, so it stays alive).
  void use(const std::shared_ptr<const PrefilteredEnvironment>& env);
  // Binds the specular chain, the BRDF table and the irradiance map to these texture units.
  void bind(GLint specular_unit, GLint lut_unit, GLint irradiance_unit) const;
  const PrefilteredEnvironment* environment() const { return env_.get(); }

 private:
  const GlApi& gl_;
  std::shared_ptr<const PrefilteredEnvironment> env_;
  GLuint specular_ = 0;
  GLuint lut_ = 0;
  GLuint irradiance_ = 0;
};

}  // namespace glskin::gpu
