// Every file in shaders/ passes glslangValidator (the Khronos reference front end), and the lint
// itself rejects a broken shader, so a pass means something.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

// Runs glslangValidator on `path` (the stage comes from the extension); returns its exit status and
// its output in `log`.
int lint(const fs::path& path, std::string& log) {
  const fs::path out = fs::path(GLSKIN_LINT_SCRATCH) / (path.filename().string() + ".log");
  const std::string command = std::string("\"") + GLSKIN_GLSLANG_VALIDATOR + "\" \"" + path.string() +
                              "\" > \"" + out.string() + "\" 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream in(out);
  log.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return status;
}

class GpuShaderLint : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_NE(std::string(GLSKIN_GLSLANG_VALIDATOR).find("glslangValidator"), std::string::npos)
        << "glslangValidator not found (Debian package glslang-tools)";
    fs::create_directories(GLSKIN_LINT_SCRATCH);
  }
};

TEST_F(GpuShaderLint, EveryShaderFileValidates) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(GLSKIN_SHADER_DIR)) {
    // *.glsl are pieces inserted into a stage (IblVariantValidates checks them in place).
    if (entry.is_regular_file() && entry.path().extension() != ".glsl") files.push_back(entry.path());
  }
  // skin.vert, mesh.frag, lines.vert, lines.frag at least.
  ASSERT_GE(files.size(), 4u);
  for (const fs::path& file : files) {
    std::string log;
    EXPECT_EQ(lint(file, log), 0) << file << ":\n" << log;
    std::ifstream in(file);
    std::string first_line;
    std::getline(in, first_line);
    EXPECT_EQ(first_line, "#version 330 core") << file;
  }
}

// mesh.frag's image-based-lighting variant as the renderer assembles it (variant_source): the defines and
// shaders/ibl.glsl after the #version line, with every texture slot on.
TEST_F(GpuShaderLint, IblVariantValidates) {
  const auto read = [](const fs::path& path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  std::string mesh = read(fs::path(GLSKIN_SHADER_DIR) / "mesh.frag");
  const size_t line_end = mesh.find('\n') + 1;
  mesh.insert(line_end,
              "#define HAS_METALLIC_ROUGHNESS_TEXTURE\n#define HAS_NORMAL_TEXTURE\n"
              "#define HAS_OCCLUSION_TEXTURE\n#define HAS_EMISSIVE_TEXTURE\n#define HAS_IBL\n" +
                  read(fs::path(GLSKIN_SHADER_DIR) / "ibl.glsl"));
  const fs::path variant = fs::path(GLSKIN_LINT_SCRATCH) / "mesh_ibl.frag";
  std::ofstream(variant) << mesh;
  std::string log;
  EXPECT_EQ(lint(variant, log), 0) << log;
}

TEST_F(GpuShaderLint, RejectsABrokenShader) {
  const fs::path broken = fs::path(GLSKIN_LINT_SCRATCH) / "broken.frag";
  std::ofstream(broken) << "#version 330 core\nout vec4 c;\nvoid main() { c = undefined_name; }\n";
  std::string log;
  EXPECT_NE(lint(broken, log), 0) << log;
  EXPECT_NE(log.find("undefined_name"), std::string::npos) << log;
}

}  // namespace
