#include "opal/util/NumberList.h"

#include <gtest/gtest.h>

using namespace opal;

TEST(NumberList, ReadsCommaSeparatedNumbersWithSpacesAround) {
    auto values = parseNumberList("enamel.sigma_s", " 0.60, 1.05 ,1.86e0");
    ASSERT_TRUE(values) << values.error();
    ASSERT_EQ(values->size(), 3u);
    EXPECT_DOUBLE_EQ((*values)[0], 0.60);
    EXPECT_DOUBLE_EQ((*values)[1], 1.05);
    EXPECT_DOUBLE_EQ((*values)[2], 1.86);
    auto one = parseNumberList("p_t", "-2");
    ASSERT_TRUE(one);
    EXPECT_EQ(*one, std::vector<double>{-2.0});
}

TEST(NumberList, NamesTheSettingAndThePieceThatIsNotANumber) {
    for (const auto& [text, piece] : std::vector<std::pair<const char*, const char*>>{
             {"1,,2", ""}, {"1,x", "x"}, {"0.5mm", "0.5mm"}, {"", ""}, {"1,inf", "inf"}, {"nan", "nan"}, {"1 2", "1 2"}}) {
        const auto values = parseNumberList("g", text);
        ASSERT_FALSE(values) << text;
        EXPECT_EQ(values.error(), std::string("g: \"") + piece + "\" is not a number") << text;
    }
}
