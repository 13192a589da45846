#include "opal/render/RenderGraph.h"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>

namespace opal {

std::string_view toString(TextureFormat format) {
    switch (format) {
        case TextureFormat::RGBA8: return "rgba8";
        case TextureFormat::RGBA16F: return "rgba16f";
        case TextureFormat::RGBA32F: return "rgba32f";
        case TextureFormat::R32F: return "r32f";
        case TextureFormat::RG32F: return "rg32f";
        case TextureFormat::Depth32F: return "depth32f";
    }
    return "?";
}

void RenderGraph::addPass(PassDeclaration declaration) { passes_.push_back(std::move(declaration)); }

Result<CompiledGraph> RenderGraph::compile(const std::vector<std::string>& wanted_outputs) const {
    std::map<std::string, std::size_t> producer;
    for (std::size_t i = 0; i < passes_.size(); ++i) {
        for (const TextureDesc& texture : passes_[i].writes) {
            const auto [it, inserted] = producer.emplace(texture.name, i);
            if (!inserted)
                return makeError("render graph: passes '" + passes_[it->second].name + "' and '" + passes_[i].name +
                                 "' both write '" + texture.name + "'");
        }
    }
    for (const PassDeclaration& pass : passes_)
        for (const std::string& read : pass.reads)
            if (!producer.count(read))
                return makeError("render graph: pass '" + pass.name + "' reads '" + read + "', which no pass writes");

    // Depth-first from the wanted outputs: post-order is an execution order, and a pass met
    // again while still on the stack closes a cycle.
    enum class Mark { None, Active, Done };
    std::vector<Mark> marks(passes_.size(), Mark::None);
    CompiledGraph compiled;
    std::vector<std::string> path;
    std::string cycle;
    auto visit = [&](auto&& self, std::size_t i) -> bool {
        if (marks[i] == Mark::Done) return true;
        if (marks[i] == Mark::Active) {
            const auto start = std::find(path.begin(), path.end(), passes_[i].name);
            for (auto it = start; it != path.end(); ++it) cycle += *it + " -> ";
            cycle += passes_[i].name;
            return false;
        }
        marks[i] = Mark::Active;
        path.push_back(passes_[i].name);
        for (const std::string& read : passes_[i].reads)
            if (!self(self, producer.at(read))) return false;
        path.pop_back();
        marks[i] = Mark::Done;
        compiled.order.push_back(i);
        return true;
    };
    for (const std::string& output : wanted_outputs) {
        const auto it = producer.find(output);
        if (it == producer.end()) return makeError("render graph: no pass writes the output '" + output + "'");
        if (!visit(visit, it->second)) return makeError("render graph: cycle " + cycle);
    }
    for (const std::size_t i : compiled.order)
        for (const TextureDesc& texture : passes_[i].writes) compiled.textures.push_back(texture);
    for (std::size_t i = 0; i < passes_.size(); ++i)
        if (marks[i] != Mark::Done) compiled.culled.push_back(passes_[i].name);
    return compiled;
}

std::string RenderGraph::describe(const CompiledGraph& compiled) const {
    std::ostringstream out;
    for (const std::size_t i : compiled.order) {
        const PassDeclaration& pass = passes_[i];
        out << pass.name << ":";
        for (std::size_t r = 0; r < pass.reads.size(); ++r) out << (r ? ", " : " ") << pass.reads[r];
        out << " ->";
        for (std::size_t w = 0; w < pass.writes.size(); ++w)
            out << (w ? ", " : " ") << pass.writes[w].name << " (" << toString(pass.writes[w].format) << ")";
        out << "\n";
    }
    for (const std::string& name : compiled.culled) out << name << ": culled (nothing wanted reads it)\n";
    return out.str();
}

}  // namespace opal
