#include "opal/util/UnfilledVector.h"

#include <glm/vec3.hpp>
#include <gtest/gtest.h>

#include <cstdint>

using namespace opal;

// Elements made with a value have it, and a resize keeps the elements there were (only the new
// ones are left unwritten).
TEST(UnfilledVector, KeepsWhatWasWrittenAcrossAResize) {
    UnfilledVector<std::uint32_t> numbers(3, 7u);
    numbers.push_back(9u);
    numbers.resize(1000);
    ASSERT_EQ(numbers.size(), 1000u);
    EXPECT_EQ(numbers[0], 7u);
    EXPECT_EQ(numbers[2], 7u);
    EXPECT_EQ(numbers[3], 9u);
    for (std::size_t i = 4; i < numbers.size(); ++i) numbers[i] = std::uint32_t(i);
    numbers.resize(2000);
    EXPECT_EQ(numbers[999], 999u);
}

// makeAt makes an element of a type with a constructor of its own in place.
TEST(UnfilledVector, MakesAnElementInPlace) {
    UnfilledVector<glm::dvec3> points;
    points.resize(4);
    for (std::size_t i = 0; i < points.size(); ++i) makeAt(points, i, double(i), 2.0 * double(i), -1.0);
    EXPECT_EQ(points[3], glm::dvec3(3.0, 6.0, -1.0));
    EXPECT_EQ(points[0], glm::dvec3(0.0, 0.0, -1.0));
}
