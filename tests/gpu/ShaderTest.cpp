// Shader files: #include resolution, errors that name file and line, reload that keeps the last good program.
#include <gtest/gtest.h>

#include <fstream>

#include "gl/Program.h"
#include "support/GltfWriter.h"
#include "support/GpuTest.h"

using namespace svogi;

namespace {
void writeFile(const std::filesystem::path& p, const std::string& text) {
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p) << text;
}
}  // namespace

class Shaders : public test::GpuTest {};

TEST_F(Shaders, IncludesAreExpandedOnceWithLineDirectives) {
    const auto root = test::testOutputDir("shaders/include");
    writeFile(root / "lib/a.glsl", "float a() { return 1.0; }\n");
    writeFile(root / "lib/b.glsl", "#include \"a.glsl\"\nfloat b() { return a(); }\n");
    writeFile(root / "main.comp",
              "#include \"lib/a.glsl\"\n#include \"lib/b.glsl\"\nlayout(local_size_x = 1) in;\nvoid main() { "
              "b(); }\n");
    std::vector<std::string> files;
    const std::string src = gl::preprocessShader(root, "main.comp", {"FOO=1"}, files);
    EXPECT_EQ(src.rfind("#version 450 core\n#define FOO 1\n", 0), 0u);
    ASSERT_EQ(files.size(), 3u);  // main, a (once), b
    EXPECT_EQ(files[1], "shaders/lib/a.glsl");
    gl::Program p({{GL_COMPUTE_SHADER, "main.comp"}}, {}, root);
    EXPECT_NE(p.id(), 0u);
}

TEST_F(Shaders, CompileErrorNamesFileAndLine) {
    const auto root = test::testOutputDir("shaders/error");
    writeFile(root / "inc.glsl", "float ok() { return 1.0; }\nfloat broken() { return undefinedThing; }\n");
    writeFile(root / "main.comp", "#include \"inc.glsl\"\nlayout(local_size_x = 1) in;\nvoid main() {}\n");
    try {
        gl::Program p({{GL_COMPUTE_SHADER, "main.comp"}}, {}, root);
        FAIL() << "compile must fail";
    } catch (const gl::ShaderError& e) {
        EXPECT_NE(std::string(e.what()).find("shaders/inc.glsl:2:"), std::string::npos) << e.what();
    }
    test::glContext().debug().resetErrors();  // a failed compile is reported through KHR_debug too
}

TEST_F(Shaders, MissingIncludeIsReported) {
    const auto root = test::testOutputDir("shaders/missing");
    writeFile(root / "main.comp", "#include \"nowhere.glsl\"\nvoid main() {}\n");
    try {
        gl::Program p({{GL_COMPUTE_SHADER, "main.comp"}}, {}, root);
        FAIL() << "must fail";
    } catch (const gl::ShaderError& e) {
        EXPECT_NE(std::string(e.what()).find("nowhere.glsl: cannot open (included from shaders/main.comp:1)"),
                  std::string::npos)
            << e.what();
    }
}

TEST_F(Shaders, ReloadKeepsTheLastGoodProgram) {
    const auto root = test::testOutputDir("shaders/reload");
    writeFile(root / "main.comp", "layout(local_size_x = 1) in;\nvoid main() {}\n");
    gl::Program p({{GL_COMPUTE_SHADER, "main.comp"}}, {}, root);
    const GLuint good = p.id();
    writeFile(root / "main.comp", "layout(local_size_x = 1) in;\nvoid main() { nope(); }\n");
    std::string error;
    EXPECT_FALSE(p.reload(&error));
    EXPECT_NE(error.find("shaders/main.comp:2:"), std::string::npos) << error;
    EXPECT_EQ(p.id(), good);
    writeFile(root / "main.comp", "layout(local_size_x = 2) in;\nvoid main() {}\n");
    EXPECT_TRUE(p.reload(&error));
    EXPECT_NE(p.id(), 0u);
    test::glContext().debug().resetErrors();
}

TEST_F(Shaders, EveryShippedProgramBuilds) {
    // The renderer compiles its programs on construction and its view variants on first use.
    test::GltfWriter w;
    const int m = w.addMaterial({});
    w.addQuad({-1, 0, 1}, {1, 0, 1}, {1, 0, -1}, {-1, 0, -1}, m);
    w.addCamera("c", {0, 2, 2}, {0, 0, 0}, 1.0f);
    const scene::Scene s = scene::loadScene(w.write(test::testOutputDir("shaders"), "quad"));
    frame::Renderer r(test::glContext().info(), s);
    for (const auto& name : frame::viewNames()) {
        EXPECT_NO_THROW(test::renderView(r, *s.findCamera("c"), 16, 16, name)) << name;
    }
}
