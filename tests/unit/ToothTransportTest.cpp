// The light through a tooth's own shape as its vertices get it (render/ToothTransport.h).

#include "opal/optics/SphericalHarmonics.h"
#include "opal/render/ToothTransport.h"

#include "Icosphere.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <string>

#include <unistd.h>

using namespace opal;

namespace {
// Two nested balls, 6 mm and 4.7 mm, with a sphere's normals.
std::shared_ptr<const ToothTransport::Surfaces> nestedBalls() {
    auto surfaces = std::make_shared<ToothTransport::Surfaces>();
    surfaces->shape.enamel = test::icosphere(4, 6.f);
    surfaces->shape.dentine = test::icosphere(4, 4.7f);
    for (const glm::vec3& p : surfaces->shape.enamel.positions) surfaces->shape.enamel_normals.push_back(glm::normalize(p));
    for (const glm::vec3& p : surfaces->shape.dentine.positions) surfaces->shape.dentine_normals.push_back(glm::normalize(p));
    surfaces->enamel_area_mm2 = 4.0 * std::numbers::pi * 36.0;
    return surfaces;
}
}  // namespace

TEST(ToothTransport, ADraftWalksLightIsAllButFlatOverTheViewDirection) {
    // A draft walks 16 paths a sample: the slope of its light over the direction it leaves in
    // (s, optics/SurfaceTransport.h) has a noise there as large as the slope itself, and would
    // turn the light this way and that with the view. Weighted by 16 / 256 it is all but flat
    // (measured 0.011 on average; unweighted, 0.18). Lit from +x, so that there is a slope.
    const std::string cache = (std::filesystem::temp_directory_path() / ("opal-tooth-transport-test-" + std::to_string(::getpid()))).string();
    ::setenv("OPAL_CACHE_DIR", cache.c_str(), 1);
    ::setenv("OPAL_SURFACE_TRANSPORT", "draft", 1);
    ToothTransport transport;
    transport.request(nullptr, nullptr, Material::paperDefaults(), nestedBalls(), true);
    ::unsetenv("OPAL_SURFACE_TRANSPORT");
    ::unsetenv("OPAL_CACHE_DIR");
    std::filesystem::remove_all(cache);
    std::array<glm::dvec3, optics::kHarmonics> light{};
    light[0] = glm::dvec3(4.0 * std::numbers::pi * 0.282094791773878);
    light[3] = glm::dvec3(4.0 * std::numbers::pi / 3.0 * 0.488602511902920);
    const std::vector<glm::vec4> per_vertex = transport.vertexLight(light);
    const std::size_t vertices = transport.vertexCount();
    ASSERT_GT(vertices, 0u);
    ASSERT_EQ(per_vertex.size(), ToothTransport::kVertexLight * vertices);
    double slope = 0.0;
    for (std::size_t v = 0; v < vertices; ++v) slope += glm::length(glm::vec3(per_vertex[ToothTransport::kVertexLight * v + 3]));
    slope /= double(vertices);
    EXPECT_GT(slope, 0.0) << "the slope is weighted, not dropped";
    EXPECT_LT(slope, 0.05);
}
