#include "opal/render/ShaderPass.h"

#include <QOpenGLFunctions_4_5_Core>

namespace opal {

ShaderPass::ShaderPass(std::string vertex_file, std::string fragment_file)
    : vertex_file_(std::move(vertex_file)), fragment_file_(std::move(fragment_file)) {}

Status ShaderPass::doInitialise(GpuContext& gpu) {
    auto program = gpu.shaders.buildProgram(gpu.gl, vertex_file_, fragment_file_);
    if (!program) return makeError(program.error());
    program_ = *program;
    return Status::success();
}

void ShaderPass::doRelease(QOpenGLFunctions_4_5_Core& gl) {
    releaseResources(gl);
    if (program_) gl.glDeleteProgram(program_);
    program_ = 0;
}

}  // namespace opal
