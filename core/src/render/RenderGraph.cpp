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

std::string TextureAliases::reading(const std::string& name) const {
    if (const auto it = read.find(name); it != read.end()) return it->second;
    if (const auto it = write.find(name); it != write.end()) return it->second;  // a pass reading what it wrote
    return name;
}

std::string TextureAliases::writing(const std::string& name) const {
    const auto it = write.find(name);
    return it == write.end() ? name : it->second;
}

namespace {
std::string version(const std::string& name, std::size_t index) { return name + "@" + std::to_string(index); }
}  // namespace

Result<CompiledGraph> RenderGraph::compile(const std::vector<std::string>& wanted_outputs) const {
    std::map<std::string, std::size_t> writer;
    std::map<std::string, TextureFormat> format;
    for (std::size_t i = 0; i < passes_.size(); ++i) {
        for (const TextureDesc& texture : passes_[i].writes) {
            const auto [it, inserted] = writer.emplace(texture.name, i);
            if (!inserted)
                return makeError("render graph: passes '" + passes_[it->second].name + "' and '" + passes_[i].name +
                                 "' both write '" + texture.name + "'");
            format[texture.name] = texture.format;
        }
    }

    // Each modification becomes a version of its own (see the header); the declarations are
    // rewritten to physical names, and the rest of the compile sees only reads and writes.
    std::vector<PassDeclaration> physical(passes_.size());
    CompiledGraph compiled;
    compiled.aliases.resize(passes_.size());
    std::map<std::string, std::vector<std::size_t>> modifiers;
    for (std::size_t i = 0; i < passes_.size(); ++i) {
        for (const std::string& name : passes_[i].modifies) {
            if (!writer.count(name))
                return makeError("render graph: pass '" + passes_[i].name + "' modifies '" + name +
                                 "', which no pass writes");
            if (writer.at(name) == i)
                return makeError("render graph: pass '" + passes_[i].name + "' both writes and modifies '" + name + "'");
            modifiers[name].push_back(i);
        }
    }
    for (const auto& [name, chain] : modifiers) {
        compiled.aliases[writer.at(name)].write[name] = version(name, 0);
        for (std::size_t k = 0; k < chain.size(); ++k) {
            compiled.aliases[chain[k]].read[name] = version(name, k);
            compiled.aliases[chain[k]].write[name] = k + 1 == chain.size() ? name : version(name, k + 1);
        }
    }
    std::map<std::string, std::size_t> producer;
    for (std::size_t i = 0; i < passes_.size(); ++i) {
        const TextureAliases& alias = compiled.aliases[i];
        physical[i].name = passes_[i].name;
        for (const TextureDesc& texture : passes_[i].writes)
            physical[i].writes.push_back({alias.writing(texture.name), texture.format});
        for (const std::string& name : passes_[i].modifies) {
            physical[i].reads.push_back(alias.reading(name));
            physical[i].writes.push_back({alias.writing(name), format.at(name)});
        }
        for (const std::string& read : passes_[i].reads)
            if (std::find(passes_[i].modifies.begin(), passes_[i].modifies.end(), read) == passes_[i].modifies.end())
                physical[i].reads.push_back(read);
        for (const TextureDesc& texture : physical[i].writes) producer[texture.name] = i;
    }

    for (const PassDeclaration& pass : physical)
        for (const std::string& read : pass.reads)
            if (!producer.count(read))
                return makeError("render graph: pass '" + pass.name + "' reads '" + read + "', which no pass writes");

    // Depth-first from the wanted outputs: post-order is an execution order, and a pass met
    // again while still on the stack closes a cycle.
    enum class Mark { None, Active, Done };
    std::vector<Mark> marks(passes_.size(), Mark::None);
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
        for (const std::string& read : physical[i].reads)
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
        for (const TextureDesc& texture : physical[i].writes) compiled.textures.push_back(texture);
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
        for (std::size_t m = 0; m < pass.modifies.size(); ++m)
            out << (m || !pass.writes.empty() ? ", " : " ") << "modifies " << pass.modifies[m];
        out << "\n";
    }
    for (const std::string& name : compiled.culled) out << name << ": culled (nothing wanted reads it)\n";
    return out.str();
}

}  // namespace opal
