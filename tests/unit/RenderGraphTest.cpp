#include "opal/render/RenderGraph.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace opal;

namespace {
PassDeclaration pass(std::string name, std::vector<std::string> reads, std::vector<std::string> writes) {
    PassDeclaration declaration{std::move(name), std::move(reads), {}};
    for (auto& w : writes) declaration.writes.push_back({w, TextureFormat::RGBA16F});
    return declaration;
}
std::vector<std::string> orderedNames(const RenderGraph& graph, const CompiledGraph& compiled) {
    std::vector<std::string> names;
    for (auto i : compiled.order) names.push_back(graph.passes()[i].name);
    return names;
}
}  // namespace

TEST(RenderGraph, OrdersPassesByWhatTheyReadRegardlessOfInsertionOrder) {
    RenderGraph graph;
    graph.addPass(pass("display", {"radiance"}, {"display"}));
    graph.addPass(pass("shade", {"position", "normal"}, {"radiance"}));
    graph.addPass(pass("gbuffer", {}, {"position", "normal"}));
    auto compiled = graph.compile({"display"});
    ASSERT_TRUE(compiled) << compiled.error();
    EXPECT_EQ(orderedNames(graph, *compiled), (std::vector<std::string>{"gbuffer", "shade", "display"}));
    EXPECT_EQ(compiled->textures.size(), 4u);
    EXPECT_TRUE(compiled->culled.empty());
}

TEST(RenderGraph, CullsPassesThatNoWantedOutputNeeds) {
    RenderGraph graph;
    graph.addPass(pass("gbuffer", {}, {"position"}));
    graph.addPass(pass("debug-view", {"position"}, {"debug"}));
    graph.addPass(pass("shade", {"position"}, {"radiance"}));
    auto compiled = graph.compile({"radiance"});
    ASSERT_TRUE(compiled) << compiled.error();
    EXPECT_EQ(orderedNames(graph, *compiled), (std::vector<std::string>{"gbuffer", "shade"}));
    EXPECT_EQ(compiled->culled, std::vector<std::string>{"debug-view"});
    EXPECT_NE(graph.describe(*compiled).find("debug-view: culled"), std::string::npos);
}

TEST(RenderGraph, NamesAMissingProducer) {
    RenderGraph graph;
    graph.addPass(pass("shade", {"thickness"}, {"radiance"}));
    auto compiled = graph.compile({"radiance"});
    ASSERT_FALSE(compiled);
    EXPECT_EQ(compiled.error(), "render graph: pass 'shade' reads 'thickness', which no pass writes");
}

TEST(RenderGraph, RefusesTwoWritersOfOneTexture) {
    RenderGraph graph;
    graph.addPass(pass("a", {}, {"radiance"}));
    graph.addPass(pass("b", {}, {"radiance"}));
    auto compiled = graph.compile({"radiance"});
    ASSERT_FALSE(compiled);
    EXPECT_EQ(compiled.error(), "render graph: passes 'a' and 'b' both write 'radiance'");
}

TEST(RenderGraph, ReportsACycleWithItsPasses) {
    RenderGraph graph;
    graph.addPass(pass("a", {"y"}, {"x"}));
    graph.addPass(pass("b", {"x"}, {"y"}));
    graph.addPass(pass("out", {"y"}, {"display"}));
    auto compiled = graph.compile({"display"});
    ASSERT_FALSE(compiled);
    EXPECT_NE(compiled.error().find("cycle b -> a -> b"), std::string::npos) << compiled.error();
}

TEST(RenderGraph, NamesAWantedOutputThatNobodyWrites) {
    RenderGraph graph;
    graph.addPass(pass("a", {}, {"x"}));
    auto compiled = graph.compile({"display"});
    ASSERT_FALSE(compiled);
    EXPECT_EQ(compiled.error(), "render graph: no pass writes the output 'display'");
}

namespace {
PassDeclaration modifier(std::string name, std::vector<std::string> reads, std::vector<std::string> modifies) {
    PassDeclaration declaration{std::move(name), std::move(reads), {}};
    declaration.modifies = std::move(modifies);
    return declaration;
}
}  // namespace

TEST(RenderGraph, ChainsModifiersOfATextureInTheOrderTheyWereAdded) {
    RenderGraph graph;
    graph.addPass(pass("display", {"radiance"}, {"display"}));
    graph.addPass(modifier("stains", {"position"}, {"radiance"}));
    graph.addPass(pass("shade", {"position"}, {"radiance"}));
    graph.addPass(modifier("glow", {}, {"radiance"}));
    graph.addPass(pass("gbuffer", {}, {"position"}));
    auto compiled = graph.compile({"display"});
    ASSERT_TRUE(compiled) << compiled.error();
    EXPECT_EQ(orderedNames(graph, *compiled),
              (std::vector<std::string>{"gbuffer", "shade", "stains", "glow", "display"}));
    // The writer fills version 0, each modifier reads the one before, and the last one writes the
    // plain name that the display pass reads.
    EXPECT_EQ(compiled->aliases[2].writing("radiance"), "radiance@0");
    EXPECT_EQ(compiled->aliases[1].reading("radiance"), "radiance@0");
    EXPECT_EQ(compiled->aliases[1].writing("radiance"), "radiance@1");
    EXPECT_EQ(compiled->aliases[3].reading("radiance"), "radiance@1");
    EXPECT_EQ(compiled->aliases[3].writing("radiance"), "radiance");
    EXPECT_EQ(compiled->aliases[0].reading("radiance"), "radiance");
    EXPECT_EQ(compiled->aliases[1].reading("position"), "position");
    std::vector<std::string> textures;
    for (const auto& texture : compiled->textures) textures.push_back(texture.name);
    std::sort(textures.begin(), textures.end());
    EXPECT_EQ(textures, (std::vector<std::string>{"display", "position", "radiance", "radiance@0", "radiance@1"}));
    EXPECT_NE(graph.describe(*compiled).find("stains: position -> modifies radiance"), std::string::npos)
        << graph.describe(*compiled);
}

TEST(RenderGraph, AModifiedVersionKeepsTheWritersFormat) {
    RenderGraph graph;
    graph.addPass({"shade", {}, {{"radiance", TextureFormat::RGBA32F}}});
    graph.addPass(modifier("stains", {}, {"radiance"}));
    auto compiled = graph.compile({"radiance"});
    ASSERT_TRUE(compiled) << compiled.error();
    ASSERT_EQ(compiled->textures.size(), 2u);
    for (const auto& texture : compiled->textures) EXPECT_EQ(texture.format, TextureFormat::RGBA32F) << texture.name;
}

TEST(RenderGraph, ModifiersAreCulledWithWhatTheyModify) {
    RenderGraph graph;
    graph.addPass(pass("shade", {}, {"radiance"}));
    graph.addPass(pass("debug", {}, {"debug"}));
    graph.addPass(modifier("overlay", {}, {"debug"}));
    auto compiled = graph.compile({"radiance"});
    ASSERT_TRUE(compiled) << compiled.error();
    EXPECT_EQ(compiled->culled, (std::vector<std::string>{"debug", "overlay"}));
}

TEST(RenderGraph, NamesAModifierOfATextureNoPassWrites) {
    RenderGraph graph;
    graph.addPass(pass("shade", {}, {"radiance"}));
    graph.addPass(modifier("stains", {}, {"radiance.diffuse"}));
    auto compiled = graph.compile({"radiance"});
    ASSERT_FALSE(compiled);
    EXPECT_EQ(compiled.error(), "render graph: pass 'stains' modifies 'radiance.diffuse', which no pass writes");
}

TEST(RenderGraph, AModifierThatTheWriterNeedsIsACycle) {
    RenderGraph graph;
    graph.addPass(pass("shade", {"mask"}, {"radiance"}));
    graph.addPass(modifier("stains", {}, {"radiance"}));
    graph.addPass(pass("mask", {"radiance"}, {"mask"}));
    auto compiled = graph.compile({"radiance"});
    ASSERT_FALSE(compiled);
    EXPECT_NE(compiled.error().find("cycle"), std::string::npos) << compiled.error();
}
