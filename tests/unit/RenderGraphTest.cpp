#include "opal/render/RenderGraph.h"

#include <gtest/gtest.h>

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
