#include "opal/scene/EffectSettings.h"

#include <gtest/gtest.h>

using namespace opal;

namespace {
const EffectParameter severity{"stains.severity", {0.5}, 0.0, 1.0, "how much stain"};
const EffectParameter tint{"stains.optical_depth", {0.2, 0.4, 0.9}, 0.0, 5.0, "per channel"};
}  // namespace

TEST(EffectSettings, GivesTheDefaultUntilAValueIsSet) {
    EffectSettings settings;
    EXPECT_EQ(settings.scalar(severity), 0.5);
    ASSERT_TRUE(settings.set(severity, "0.8"));
    EXPECT_EQ(settings.scalar(severity), 0.8);
    EXPECT_TRUE(settings.isSet("stains.severity"));
    settings.clear("stains.severity");
    EXPECT_EQ(settings.scalar(severity), 0.5);
}

TEST(EffectSettings, AColourTakesOneValueForAllChannelsOrThree) {
    EffectSettings settings;
    ASSERT_TRUE(settings.set(tint, "1.5"));
    EXPECT_EQ(settings.value(tint), (std::vector<double>{1.5, 1.5, 1.5}));
    ASSERT_TRUE(settings.set(tint, "0.1,0.2,0.3"));
    EXPECT_EQ(settings.value(tint), (std::vector<double>{0.1, 0.2, 0.3}));
    const Status two = settings.set(tint, "0.1,0.2");
    ASSERT_FALSE(two);
    EXPECT_EQ(two.error(), "stains.optical_depth takes 3 values, not 2");
    EXPECT_EQ(settings.value(tint), (std::vector<double>{0.1, 0.2, 0.3})) << "a refused value changes nothing";
}

TEST(EffectSettings, RefusesValuesOutsideTheRangeAndWhatIsNotANumber) {
    EffectSettings settings;
    const Status high = settings.set(severity, "1.5");
    ASSERT_FALSE(high);
    EXPECT_EQ(high.error(), "stains.severity = 1.5 is outside 0 .. 1");
    const Status word = settings.set(severity, "lots");
    ASSERT_FALSE(word);
    EXPECT_EQ(word.error(), "stains.severity: \"lots\" is not a number");
    EXPECT_FALSE(settings.set(severity, "nan"));
    EXPECT_FALSE(settings.set(severity, ""));
    EXPECT_FALSE(settings.isSet("stains.severity"));
}
