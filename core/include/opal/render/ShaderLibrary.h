#pragma once
// GLSL sources come from files: the copies built into the program's resources (":/opal/shaders"),
// or, for shader development, directories on disk that override them file by file
// ($OPAL_SHADER_PATH, a list like PATH, first match wins; or setOverrideDirectory). A plugin's own
// shaders are built into its library under the same prefix, so `#include "include/optics.glsl"`
// in a plugin's shader finds the host's shared files. #line directives keep compiler messages
// pointing at the right file and line.

#include "opal/util/Result.h"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

class QOpenGLFunctions_4_5_Core;

namespace opal {

struct ShaderSource {
    std::string text;                        // ready to compile, #version first
    std::vector<std::string> files;          // file index used in #line -> file name
};

class ShaderLibrary {
public:
    ShaderLibrary();  // reads $OPAL_SHADER_PATH

    // Replaces the override directories with this one.
    void setOverrideDirectory(std::filesystem::path directory) { override_dirs_ = {std::move(directory)}; }
    const std::vector<std::filesystem::path>& overrideDirectories() const { return override_dirs_; }
    void addSearchDirectory(std::filesystem::path directory) { extra_dirs_.push_back(std::move(directory)); }
    // A file made at run time (the display transform's GLSL), found before any other.
    void setGeneratedFile(const std::string& name, std::string text);

    // The raw text of one file, from the override directory first.
    Result<std::string> readFile(const std::string& name) const;

    // The file with its includes resolved and a prologue of #defines, after "#version 450 core".
    Result<ShaderSource> preprocess(const std::string& name, const std::string& prologue = {}) const;

    // Compiles and links a program from a vertex and a fragment shader file. A compile error
    // message names the GLSL file and line as the compiler reported them.
    Result<unsigned> buildProgram(QOpenGLFunctions_4_5_Core& gl, const std::string& vertex_file,
                                  const std::string& fragment_file, const std::string& prologue = {}) const;

private:
    Status expand(const std::string& name, std::string& out, std::vector<std::string>& files, int depth) const;

    std::vector<std::filesystem::path> override_dirs_;
    std::vector<std::filesystem::path> extra_dirs_;
    std::map<std::string, std::string> generated_;
};

// Rewrites "0(12) : error ..." (Mesa: "0:12(3): error") so that the file index becomes its name.
std::string annotateCompilerLog(const std::string& log, const std::vector<std::string>& files);

// The directories of $OPAL_SHADER_PATH, in order.
std::vector<std::filesystem::path> shaderOverridePath();

}  // namespace opal
