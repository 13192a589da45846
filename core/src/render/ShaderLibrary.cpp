#include "opal/render/ShaderLibrary.h"

#include "opal/util/Paths.h"

#include <QFile>
#include <QOpenGLFunctions_4_5_Core>

#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

namespace opal {

std::vector<std::filesystem::path> shaderOverridePath() { return splitPathList(std::getenv("OPAL_SHADER_PATH")); }

ShaderLibrary::ShaderLibrary() : override_dirs_(shaderOverridePath()) {}

void ShaderLibrary::setGeneratedFile(const std::string& name, std::string text) { generated_[name] = std::move(text); }

Result<std::string> ShaderLibrary::readFile(const std::string& name) const {
    if (const auto it = generated_.find(name); it != generated_.end()) return it->second;
    std::vector<std::filesystem::path> dirs = override_dirs_;
    dirs.insert(dirs.end(), extra_dirs_.begin(), extra_dirs_.end());
    for (const auto& dir : dirs) {
        std::ifstream in(dir / name, std::ios::binary);
        if (in) {
            std::ostringstream text;
            text << in.rdbuf();
            return text.str();
        }
    }
    QFile resource(QString::fromStdString(":/opal/shaders/" + name));
    if (resource.open(QIODevice::ReadOnly)) return resource.readAll().toStdString();
    std::string searched = "built-in resources";
    for (const auto& dir : dirs) searched += ", " + dir.string();
    return makeError("shader '" + name + "' not found (" + searched + ")");
}

Status ShaderLibrary::expand(const std::string& name, std::string& out, std::vector<std::string>& files,
                             int depth) const {
    if (depth > 16) return makeError("shader '" + name + "': includes nest deeper than 16 (a cycle?)");
    auto text = readFile(name);
    if (!text) return makeError(text.error());
    const int file_index = static_cast<int>(files.size());
    files.push_back(name);
    std::istringstream lines(*text);
    std::string line;
    int line_number = 0;
    static const std::regex include_pattern(R"(^\s*#\s*include\s+"([^"]+)\"\s*$)");
    out += "#line 1 " + std::to_string(file_index) + "\n";
    while (std::getline(lines, line)) {
        ++line_number;
        std::smatch match;
        if (std::regex_match(line, match, include_pattern)) {
            const Status included = expand(match[1].str(), out, files, depth + 1);
            if (!included)
                return makeError(included.error() + "\n  included from " + name + ":" + std::to_string(line_number));
            out += "#line " + std::to_string(line_number + 1) + " " + std::to_string(file_index) + "\n";
        } else if (line.rfind("#version", 0) == 0) {
            out += "\n";  // the library writes the one #version line itself
        } else {
            out += line + "\n";
        }
    }
    return Status::success();
}

Result<ShaderSource> ShaderLibrary::preprocess(const std::string& name, const std::string& prologue) const {
    ShaderSource source;
    source.text = "#version 450 core\n" + prologue + "\n";
    const Status expanded = expand(name, source.text, source.files, 0);
    if (!expanded) return makeError(expanded.error());
    return source;
}

std::string annotateCompilerLog(const std::string& log, const std::vector<std::string>& files) {
    // Mesa writes "0:12(3): error: ..."; NVIDIA "0(12) : error ...". Both start with the file index.
    static const std::regex location(R"((^|\n)(\d+)(:(\d+)\((\d+)\)|\((\d+)\)))");
    std::string out;
    auto begin = log.cbegin();
    std::smatch match;
    while (std::regex_search(begin, log.cend(), match, location)) {
        out.append(begin, match[0].first);
        const std::size_t index = std::stoul(match[2].str());
        const std::string line = match[4].matched ? match[4].str() : match[6].str();
        const std::string file = index < files.size() ? files[index] : "file " + match[2].str();
        out += match[1].str() + file + ":" + line;
        begin = match[0].second;
    }
    out.append(begin, log.cend());
    return out;
}

namespace {
Result<unsigned> compileStage(QOpenGLFunctions_4_5_Core& gl, unsigned stage, const ShaderSource& source) {
    const unsigned shader = gl.glCreateShader(stage);
    const char* text = source.text.c_str();
    gl.glShaderSource(shader, 1, &text, nullptr);
    gl.glCompileShader(shader);
    int ok = 0;
    gl.glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        int length = 0;
        gl.glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
        std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
        gl.glGetShaderInfoLog(shader, length, nullptr, log.data());
        gl.glDeleteShader(shader);
        return makeError("GLSL compile error in " + source.files.front() + ":\n" +
                         annotateCompilerLog(log.c_str(), source.files));
    }
    return shader;
}
}  // namespace

Result<unsigned> ShaderLibrary::buildProgram(QOpenGLFunctions_4_5_Core& gl, const std::string& vertex_file,
                                             const std::string& fragment_file, const std::string& prologue) const {
    auto vertex_source = preprocess(vertex_file, prologue);
    if (!vertex_source) return makeError(vertex_source.error());
    auto fragment_source = preprocess(fragment_file, prologue);
    if (!fragment_source) return makeError(fragment_source.error());
    auto vertex = compileStage(gl, GL_VERTEX_SHADER, *vertex_source);
    if (!vertex) return makeError(vertex.error());
    auto fragment = compileStage(gl, GL_FRAGMENT_SHADER, *fragment_source);
    if (!fragment) {
        gl.glDeleteShader(*vertex);
        return makeError(fragment.error());
    }
    const unsigned program = gl.glCreateProgram();
    gl.glAttachShader(program, *vertex);
    gl.glAttachShader(program, *fragment);
    gl.glLinkProgram(program);
    gl.glDeleteShader(*vertex);
    gl.glDeleteShader(*fragment);
    int ok = 0;
    gl.glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
        int length = 0;
        gl.glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
        std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
        gl.glGetProgramInfoLog(program, length, nullptr, log.data());
        gl.glDeleteProgram(program);
        return makeError("GLSL link error in " + vertex_file + " + " + fragment_file + ":\n" + log.c_str());
    }
    return program;
}

}  // namespace opal
