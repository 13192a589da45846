#include "opal/plugin/PluginKind.h"

#include <gtest/gtest.h>

using namespace opal;

TEST(ApiVersion, ParsesMajorDotMinorOnly) {
    EXPECT_EQ(ApiVersion::parse("1.0"), (ApiVersion{1, 0}));
    EXPECT_EQ(ApiVersion::parse("12.34"), (ApiVersion{12, 34}));
    EXPECT_FALSE(ApiVersion::parse("1"));
    EXPECT_FALSE(ApiVersion::parse("1.x"));
    EXPECT_FALSE(ApiVersion::parse("1.0.3"));
    EXPECT_FALSE(ApiVersion::parse("-1.0"));
    EXPECT_FALSE(ApiVersion::parse(""));
}

TEST(ApiVersion, SameMajorAndNoNewerMinorIsCompatible) {
    EXPECT_TRUE(isCompatible({1, 2}, {1, 0}));
    EXPECT_TRUE(isCompatible({1, 2}, {1, 2}));
    EXPECT_FALSE(isCompatible({1, 2}, {1, 3})) << "a plugin for a newer minor API needs a newer host";
    EXPECT_FALSE(isCompatible({1, 2}, {2, 0}));
    EXPECT_FALSE(isCompatible({2, 0}, {1, 9}));
}

TEST(PluginKind, RoundTripsItsNames) {
    for (auto kind : {PluginKind::ScanImporter, PluginKind::DentineBuilder, PluginKind::RenderPass,
                      PluginKind::Environment, PluginKind::DisplayTransform})
        EXPECT_EQ(pluginKindFromString(toString(kind)), kind);
    EXPECT_FALSE(pluginKindFromString("shader"));
}
