#pragma once
// GLSL programs built from files under shaders/, with #include "file" (each file once per program) and
// #define variants. Compile and link errors name the file and line. reload() keeps the last good program.
#include <epoxy/gl.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "gl/Objects.h"

namespace svogi::gl {

class ShaderError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

struct ShaderStage {
    GLenum type;       // GL_VERTEX_SHADER, GL_GEOMETRY_SHADER, GL_FRAGMENT_SHADER, GL_COMPUTE_SHADER
    std::string file;  // relative to the shader root, e.g. "render/gbuffer.frag"
};

// Where shader files are found: SVOGI_SHADER_DIR from the environment, else the source tree's shaders/.
std::filesystem::path defaultShaderRoot();

// Expands #include directives; `files` receives the file behind each GLSL source-string number.
std::string preprocessShader(const std::filesystem::path& root, const std::string& file,
                             const std::vector<std::string>& defines, std::vector<std::string>& files);

// Rewrites "0:12(3): error" (Mesa) and "0(12) : error" (NVIDIA) prefixes into "file:12: error".
std::string translateShaderLog(const std::string& log, const std::vector<std::string>& files);

class Program {
  public:
    Program() = default;
    // Builds at once; throws ShaderError naming the file and line on failure.
    Program(std::vector<ShaderStage> stages, std::vector<std::string> defines = {},
            std::filesystem::path root = defaultShaderRoot());

    // Rebuilds from the files on disk. On failure keeps the previous program and returns false with the
    // reason in `error`.
    bool reload(std::string* error = nullptr);

    GLuint id() const { return program_.id(); }
    void use() const { glUseProgram(program_.id()); }
    const std::string& label() const { return label_; }  // its files, "a.vert+a.frag"

  private:
    ProgramName build() const;

    std::vector<ShaderStage> stages_;
    std::vector<std::string> defines_;
    std::filesystem::path root_;
    std::string label_;
    ProgramName program_;
};

// One place to ask every program to reload (F5 in the window).
class ProgramRegistry {
  public:
    void add(Program* p) { programs_.push_back(p); }
    void remove(Program* p);
    // Returns the number of programs that failed; their errors are logged.
    int reloadAll();

  private:
    std::vector<Program*> programs_;
};

}  // namespace svogi::gl
