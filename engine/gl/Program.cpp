#include "gl/Program.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#ifndef SVOGI_SOURCE_SHADER_DIR
#error "SVOGI_SOURCE_SHADER_DIR must be defined by the build"
#endif

namespace svogi::gl {

namespace fs = std::filesystem;

fs::path defaultShaderRoot() {
    if (const char* env = std::getenv("SVOGI_SHADER_DIR")) return fs::path(env);
    return fs::path(SVOGI_SOURCE_SHADER_DIR);
}

namespace {

std::string readFile(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    if (!in) return {};
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

struct Expander {
    fs::path root;
    std::vector<std::string>& files;
    std::set<std::string> included;
    std::string out;

    void expand(const std::string& file, const std::string& from, int depth) {
        if (depth > 32) throw ShaderError(from + ": #include nested too deeply");
        const fs::path full = root / file;
        const std::string key = fs::weakly_canonical(full).string();
        if (!included.insert(key).second) return;
        if (!fs::is_regular_file(full))
            throw ShaderError("shaders/" + file + ": cannot open" +
                              (from.empty() ? "" : " (included from " + from + ")"));
        const std::string text = readFile(full);
        const int id = static_cast<int>(files.size());
        files.push_back("shaders/" + file);
        out += "#line 1 " + std::to_string(id) + "\n";
        std::istringstream lines(text);
        std::string line;
        int lineNo = 0;
        static const std::regex includeRe(R"(^\s*#\s*include\s*"([^"]+)\"\s*$)");
        static const std::regex systemIncludeRe(R"(^\s*#\s*include\s*<.*$)");
        while (std::getline(lines, line)) {
            ++lineNo;
            std::smatch m;
            if (std::regex_match(line, m, includeRe)) {
                // Relative to the including file first, then to the shader root.
                fs::path rel = fs::path(file).parent_path() / m[1].str();
                if (!fs::exists(root / rel)) rel = m[1].str();
                expand(rel.lexically_normal().string(), "shaders/" + file + ":" + std::to_string(lineNo),
                       depth + 1);
                out += "#line " + std::to_string(lineNo + 1) + " " + std::to_string(id) + "\n";
            } else if (std::regex_match(line, systemIncludeRe)) {
                out += "\n";  // C++-only includes inside the shared headers
            } else {
                out += line;
                out += '\n';
            }
        }
    }
};

}  // namespace

std::string preprocessShader(const fs::path& root, const std::string& file,
                             const std::vector<std::string>& defines, std::vector<std::string>& files) {
    Expander e{root, files, {}, {}};
    e.out = "#version 450 core\n";
    for (const auto& d : defines) {
        std::string def = d;
        std::replace(def.begin(), def.end(), '=', ' ');
        e.out += "#define " + def + "\n";
    }
    e.expand(file, "", 0);
    return e.out;
}

std::string translateShaderLog(const std::string& log, const std::vector<std::string>& files) {
    static const std::regex mesa(R"(^(\d+):(\d+)\(\d+\):\s*)");
    static const std::regex nvidia(R"(^(\d+)\((\d+)\)\s*:\s*)");
    std::istringstream lines(log);
    std::string line, out;
    while (std::getline(lines, line)) {
        std::smatch m;
        if (std::regex_search(line, m, mesa) || std::regex_search(line, m, nvidia)) {
            const size_t id = std::stoul(m[1].str());
            const std::string name = id < files.size() ? files[id] : "source " + m[1].str();
            line = name + ":" + m[2].str() + ": " + m.suffix().str();
        }
        if (!line.empty()) out += line + "\n";
    }
    while (!out.empty() && out.back() == '\n') out.pop_back();
    return out;
}

Program::Program(std::vector<ShaderStage> stages, std::vector<std::string> defines, fs::path root)
    : stages_(std::move(stages)), defines_(std::move(defines)), root_(std::move(root)) {
    for (const auto& s : stages_) label_ += (label_.empty() ? "" : "+") + s.file;
    program_ = build();
}

ProgramName Program::build() const {
    ProgramName program(glCreateProgram());
    std::vector<ShaderName> shaders;
    for (const auto& stage : stages_) {
        std::vector<std::string> files;
        const std::string source = preprocessShader(root_, stage.file, defines_, files);
        ShaderName shader(glCreateShader(stage.type));
        const char* src = source.c_str();
        glShaderSource(shader.id(), 1, &src, nullptr);
        glCompileShader(shader.id());
        GLint ok = 0;
        glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
        if (!ok) {
            GLint len = 0;
            glGetShaderiv(shader.id(), GL_INFO_LOG_LENGTH, &len);
            std::string log(static_cast<size_t>(std::max(len, 1)), '\0');
            glGetShaderInfoLog(shader.id(), len, nullptr, log.data());
            log.resize(std::strlen(log.c_str()));
            throw ShaderError(translateShaderLog(log, files));
        }
        glAttachShader(program.id(), shader.id());
        shaders.push_back(std::move(shader));
    }
    glLinkProgram(program.id());
    GLint ok = 0;
    glGetProgramiv(program.id(), GL_LINK_STATUS, &ok);
    if (!ok) {
        GLint len = 0;
        glGetProgramiv(program.id(), GL_INFO_LOG_LENGTH, &len);
        std::string log(static_cast<size_t>(std::max(len, 1)), '\0');
        glGetProgramInfoLog(program.id(), len, nullptr, log.data());
        log.resize(std::strlen(log.c_str()));
        throw ShaderError(label_ + ": link failed: " + log);
    }
    for (auto& s : shaders) glDetachShader(program.id(), s.id());
    setLabel(GL_PROGRAM, program.id(), label_);
    return program;
}

bool Program::reload(std::string* error) {
    try {
        program_ = build();
        return true;
    } catch (const ShaderError& e) {
        if (error) *error = e.what();
        return false;
    }
}

void ProgramRegistry::remove(Program* p) {
    programs_.erase(std::remove(programs_.begin(), programs_.end(), p), programs_.end());
}

int ProgramRegistry::reloadAll() {
    int failed = 0;
    for (Program* p : programs_) {
        std::string error;
        if (!p->reload(&error)) {
            ++failed;
            spdlog::error("shader reload kept the last good program: {}", error);
        }
    }
    spdlog::info("reloaded {} programs, {} failed", programs_.size(), failed);
    return failed;
}

}  // namespace svogi::gl
