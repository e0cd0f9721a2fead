// Shader files: #include resolution, errors that name file and line, reload that keeps the last good program;
// shared shader functions against what they must compute.
#include <gtest/gtest.h>

#include <cmath>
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

// A leaf's opacity along a ray (shaders/voxel/octree.glsl, leafOpacityAlong, the near-field probe's), as an
// interior node's: a ray that crosses the leaf's surface at 45 degrees or steeper meets all of its coverage,
// a shallower one the tangent of its angle, one in the surface's plane none; a leaf whose fragments' normals
// disagree is the same from every side. Run on the GPU through a copy of the shader tree; fails with the
// leaf opaque from every side (checked).
TEST_F(Shaders, ALeafIsAsOpaqueAsTheRayCrossesItsSurface) {
    const auto root = test::testOutputDir("shaders/leaf_opacity");
    std::filesystem::remove_all(root);
    std::filesystem::copy(gl::defaultShaderRoot(), root, std::filesystem::copy_options::recursive);
    writeFile(root / "test/leaf_opacity.comp",
              "#define SVOGI_NO_CHILD\n#include \"../voxel/octree.glsl\"\nlayout(local_size_x = 1) in;\n"
              "layout(std430, binding = 0) buffer B { vec4 v[]; };\n"
              "void main() {\n"
              "    uint i = gl_GlobalInvocationID.x;\n"
              "    vec4 n = v[3u * i], d = v[3u * i + 1u];  // normal, agreement; direction, opacity\n"
              "    uint word = (uint(d.w) << kOpacityShift) | packFacing(n.xyz, n.w);\n"
              "    v[3u * i + 2u] = vec4(leafOpacityAlong(word, normalize(d.xyz)));\n"
              "}\n");
    struct Case {
        glm::vec3 normal;
        float agreement;
        glm::vec3 dir;
        float opacity;   // 0..255
        float expected;  // 0..1
    };
    const glm::vec3 up(0, 1, 0), diagonal = glm::normalize(glm::vec3(1, 1, 0));
    const Case cases[] = {
        {up, 1.0f, {0, -1, 0}, 255, 1.0f},         // a floor seen from above
        {up, 1.0f, {1, -1, 0}, 255, 1.0f},         // at 45 degrees: still all of it
        {up, 1.0f, {1, -0.2f, 0}, 255, 0.2f},      // grazing: the steepness of the crossing
        {up, 1.0f, {1, 0, 0}, 255, 0.0f},          // along the floor: nothing
        {up, 1.0f, {0, 0, -1}, 255, 0.0f},         // along it the other way
        {up, 1.0f, {0, 1, 0}, 128, 128 / 255.0f},  // from below, half covered
        {diagonal, 1.0f, {0, 0, 1}, 255, 0.0f},    // a tilted plane seen along a line in it
        {diagonal, 1.0f, {1, 0, 0}, 255, 1.0f},    // and across it
        {up, 0.0f, {1, 0, 0}, 200, 200 / 255.0f},  // normals that cancel: the same from every side
        {up, 0.5f, {1, 0, 0}, 255, 0.5f},          // half agreeing: halfway to isotropic
    };
    std::vector<glm::vec4> words;
    for (const Case& c : cases)
        words.insert(words.end(),
                     {glm::vec4(c.normal, c.agreement), glm::vec4(c.dir, c.opacity), glm::vec4(-1.0f)});
    gl::Buffer buffer(words.size() * sizeof(glm::vec4), words.data(), GL_DYNAMIC_STORAGE_BIT,
                      "test.leafOpacity");
    gl::Program p({{GL_COMPUTE_SHADER, "test/leaf_opacity.comp"}}, {}, root);
    p.use();
    buffer.bindBase(GL_SHADER_STORAGE_BUFFER, 0);
    glDispatchCompute(static_cast<GLuint>(std::size(cases)), 1, 1);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    std::vector<glm::vec4> out(words.size());
    buffer.download(0, out.size() * sizeof(glm::vec4), out.data());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, 0);
    for (std::size_t i = 0; i < std::size(cases); ++i)  // within the facing's 8-bit octahedral normal
        EXPECT_NEAR(out[3 * i + 2].x, cases[i].expected, 0.02) << "case " << i;
}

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

TEST_F(Shaders, ExactDivisionIsIntegerDivision) {
    // The build's means divide by a float estimate and a correction (shaders/common/exact_div.glsl): every
    // quotient must be the integer one, also where the estimate rounds across an integer (a = k b - 1).
    const auto root = test::testOutputDir("shaders/exact_div");
    std::ifstream in(gl::defaultShaderRoot() / "common/exact_div.glsl");
    writeFile(root / "exact_div.glsl", std::string(std::istreambuf_iterator<char>(in), {}));
    writeFile(root / "main.comp",
              "#include \"exact_div.glsl\"\nlayout(local_size_x = 64) in;\n"
              "layout(std430, binding = 0) buffer B { uvec4 v[]; };\n"
              "void main() { uint i = gl_GlobalInvocationID.x; v[i].z = exactDiv(v[i].x, v[i].y); }\n");
    std::vector<std::uint32_t> words;
    std::uint32_t seed = 12345;
    const auto next = [&] { return seed = seed * 1664525u + 1013904223u; };
    const auto add = [&](std::uint32_t a, std::uint32_t b) { words.insert(words.end(), {a, b, ~0u, 0u}); };
    for (std::uint32_t b = 1; b <= 520; ++b)
        for (std::uint32_t k : {0u, 1u, 2u, 127u, 255u, 256u, 4095u, 65535u, (1u << 20) - 1})
            if (std::uint64_t(k) * b + b < (1u << 31)) {
                add(k * b, b);
                if (k > 0) add(k * b - 1, b);
                add(k * b + b - 1, b);
            }
    for (int i = 0; i < 100000; ++i) {  // random pairs within the bounds: a < 2^31, a / b < 2^20
        const std::uint32_t b = 1 + next() % ((1u << 24) - 1);
        const std::uint64_t maxA = std::min<std::uint64_t>((1u << 31) - 1, std::uint64_t(b) << 20);
        add(static_cast<std::uint32_t>(next() % maxA), b);
    }
    while (words.size() % (4 * 64)) add(0, 1);
    gl::Buffer buffer(words.size() * 4, words.data(), GL_DYNAMIC_STORAGE_BIT, "test.exactDiv");
    gl::Program p({{GL_COMPUTE_SHADER, "main.comp"}}, {}, root);
    p.use();
    buffer.bindBase(GL_SHADER_STORAGE_BUFFER, 0);
    glDispatchCompute(static_cast<GLuint>(words.size() / 4 / 64), 1, 1);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    std::vector<std::uint32_t> out(words.size());
    buffer.download(0, out.size() * 4, out.data());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, 0);
    std::size_t wrong = 0;
    for (std::size_t i = 0; i < out.size(); i += 4)
        if (out[i + 2] != out[i] / out[i + 1] && wrong++ < 5)
            ADD_FAILURE() << out[i] << " / " << out[i + 1] << " = " << out[i] / out[i + 1] << ", not "
                          << out[i + 2];
    EXPECT_EQ(wrong, 0u) << "of " << out.size() / 4;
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
