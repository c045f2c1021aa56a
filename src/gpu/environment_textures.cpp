#include "gpu/environment_textures.hpp"

#include <vector>

namespace glskin::gpu {

EnvironmentTextures::~EnvironmentTextures() {
  if (specular_ != 0) gl_.DeleteTextures(1, &specular_);
  if (lut_ != 0) gl_.DeleteTextures(1, &lut_);
  if (irradiance_ != 0) gl_.DeleteTextures(1, &irradiance_);
}

void EnvironmentTextures::use(const std::shared_ptr<const PrefilteredEnvironment>& env) {
  if (env == env_ || env == nullptr) return;
  env_ = env;
  if (lut_ == 0) {
    const std::vector<glm::vec2>& table = shared_brdf_lut();
    gl_.GenTextures(1, &lut_);
    gl_.BindTexture(GL_TEXTURE_2D, lut_);
    gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_RG32F, kBrdfLutSize, kBrdfLutSize, 0, GL_RG, GL_FLOAT, table.data());
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  }
  if (specular_ == 0) gl_.GenTextures(1, &specular_);
  gl_.BindTexture(GL_TEXTURE_2D, specular_);
  const int levels = static_cast<int>(env->specular.size());
  std::vector<glm::vec4> rgba;
  for (int level = 0; level < levels; ++level) {
    const EquirectImage& image = env->specular[static_cast<size_t>(level)];
    rgba.assign(image.pixels.size(), glm::vec4(0.0f));
    for (size_t i = 0; i < rgba.size(); ++i) rgba[i] = glm::vec4(image.pixels[i], 1.0f);
    gl_.TexImage2D(GL_TEXTURE_2D, level, GL_RGBA32F, image.width, image.height, 0, GL_RGBA, GL_FLOAT,
                   rgba.data());
  }
  // The chain stops at `levels`: the texture is complete with MAX_LEVEL there.
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, levels - 1);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);  // around the horizon
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);

  if (irradiance_ == 0) gl_.GenTextures(1, &irradiance_);
  gl_.BindTexture(GL_TEXTURE_2D, irradiance_);
  rgba.assign(env->irradiance.pixels.size(), glm::vec4(0.0f));
  for (size_t i = 0; i < rgba.size(); ++i) rgba[i] = glm::vec4(env->irradiance.pixels[i], 1.0f);
  gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, env->irradiance.width, env->irradiance.height, 0, GL_RGBA,
                 GL_FLOAT, rgba.data());
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl_.BindTexture(GL_TEXTURE_2D, 0);
}

void EnvironmentTextures::bind(GLint specular_unit, GLint lut_unit, GLint irradiance_unit) const {
  gl_.ActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(specular_unit));
  gl_.BindTexture(GL_TEXTURE_2D, specular_);
  gl_.ActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(lut_unit));
  gl_.BindTexture(GL_TEXTURE_2D, lut_);
  gl_.ActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(irradiance_unit));
  gl_.BindTexture(GL_TEXTURE_2D, irradiance_);
  gl_.ActiveTexture(GL_TEXTURE0);
}

}  // namespace glskin::gpu
