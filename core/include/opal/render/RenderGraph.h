#pragma once
// The frame graph: each pass declares the textures it reads and writes; the graph orders the
// passes so that every texture is written before it is read, drops passes that nothing wanted
// depends on, and reports a missing producer, a second writer or a cycle by name. It knows
// nothing of OpenGL, so it is tested without a GPU.

#include "opal/util/Result.h"

#include <string>
#include <vector>

namespace opal {

enum class TextureFormat { RGBA8 = 1, RGBA16F, RGBA32F, R32F, RG32F, Depth32F };
std::string_view toString(TextureFormat format);

struct TextureDesc {
    std::string name;  // "enamel.front.normal"
    TextureFormat format = TextureFormat::RGBA16F;
};

struct PassDeclaration {
    std::string name;
    std::vector<std::string> reads;
    std::vector<TextureDesc> writes;
};

struct CompiledGraph {
    std::vector<std::size_t> order;      // indices into the declarations, in execution order
    std::vector<TextureDesc> textures;   // every texture a kept pass writes
    std::vector<std::string> culled;     // passes that no wanted output depends on
};

class RenderGraph {
public:
    void addPass(PassDeclaration declaration);
    const std::vector<PassDeclaration>& passes() const { return passes_; }

    Result<CompiledGraph> compile(const std::vector<std::string>& wanted_outputs) const;

    // A readable listing: one line per pass, "layers: -> enamel.front.position (rgba32f), ...".
    std::string describe(const CompiledGraph& compiled) const;

private:
    std::vector<PassDeclaration> passes_;
};

}  // namespace opal
