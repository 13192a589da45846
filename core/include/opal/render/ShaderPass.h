#pragma once
// A render pass that draws with one shader program made from two GLSL files: what most passes
// are. It builds the program when the pass is initialised and frees it on release.

#include "opal/render/RenderPass.h"

#include <string>

namespace opal {

class ShaderPass : public RenderPass {
protected:
    ShaderPass(std::string vertex_file, std::string fragment_file);
    unsigned program() const { return program_; }
    // For passes that keep GL objects besides the program; the context is current.
    virtual void releaseResources(QOpenGLFunctions_4_5_Core&) {}

private:
    Status doInitialise(GpuContext& gpu) final;
    void doRelease(QOpenGLFunctions_4_5_Core& gl) final;

    std::string vertex_file_, fragment_file_;
    unsigned program_ = 0;
};

}  // namespace opal
