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
    if (entry.is_regular_file()) files.push_back(entry.path());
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

TEST_F(GpuShaderLint, RejectsABrokenShader) {
  const fs::path broken = fs::path(GLSKIN_LINT_SCRATCH) / "broken.frag";
  std::ofstream(broken) << "#version 330 core\nout vec4 c;\nvoid main() { c = undefined_name; }\n";
  std::string log;
  EXPECT_NE(lint(broken, log), 0) << log;
  EXPECT_NE(log.find("undefined_name"), std::string::npos) << log;
}

}  // namespace
