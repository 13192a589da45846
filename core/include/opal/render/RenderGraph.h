#pragma once
// The frame graph: each pass declares the textures it reads and writes; the graph orders the
// passes so that every texture is written before it is read, drops passes that nothing wanted
// depends on, and reports a missing producer, a second writer or a cycle by name. It knows
// nothing of OpenGL, so it is tested without a GPU.
//
// A pass may also modify a texture that another pass writes (an effect on "radiance", say). A
// GPU cannot read and write one texture in a draw, so each modification is a new version: the
// writer's output goes to "radiance@0", the first modifier reads that and writes "radiance@1",
// and the last one writes "radiance" itself, which is what every other reader gets. Modifiers
// of one texture run in the order they were added. A pass keeps using the plain name: the
// FrameContext maps it to the version the pass reads or writes.

#include "opal/util/Result.h"

#include <map>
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
    std::vector<std::string> modifies{};  // read, and written anew in the same format
};

// The physical texture a pass's plain name stands for, where the two differ.
struct TextureAliases {
    std::map<std::string, std::string> read;   // "radiance" -> "radiance@0"
    std::map<std::string, std::string> write;  // "radiance" -> "radiance@1"
    std::string reading(const std::string& name) const;
    std::string writing(const std::string& name) const;
};

struct CompiledGraph {
    std::vector<std::size_t> order;      // indices into the declarations, in execution order
    std::vector<TextureDesc> textures;   // every texture a kept pass writes, by physical name
    std::vector<std::string> culled;     // passes that no wanted output depends on
    std::vector<TextureAliases> aliases; // per declaration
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
