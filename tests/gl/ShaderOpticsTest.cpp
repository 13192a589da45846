// Every function of shaders/include/optics.glsl against its CPU twin in core/optics: each is
// evaluated on a 64x64 grid of inputs into a float texture and compared (relative 1e-3).

#include "TestPaths.h"

#include "opal/optics/Fresnel.h"
#include "opal/optics/KubelkaMunk.h"
#include "opal/optics/PhaseFunction.h"
#include "opal/optics/PlainSurface.h"
#include "opal/optics/SlabScattering.h"
#include "opal/render/OffscreenContext.h"
#include "opal/render/ShaderLibrary.h"
#include "opal/scene/Material.h"

#include <QOpenGLFunctions_4_5_Core>

#include <gtest/gtest.h>

#include <functional>

using namespace opal;
using namespace opal::optics;

namespace {
constexpr int grid = 64;
const Material material = Material::paperDefaults();

class ShaderOpticsTest : public ::testing::Test {
protected:
    void SetUp() override {
        auto context = OffscreenContext::create();
        ASSERT_TRUE(context) << context.error();
        context_ = std::move(context).value();
        auto& gl = context_->gl();
        ShaderLibrary shaders;
        shaders.addSearchDirectory(test::sourceDir() / "tests" / "gl" / "shaders");
        auto program = shaders.buildProgram(gl, "fullscreen.vert", "optics_probe.frag");
        ASSERT_TRUE(program) << program.error();
        program_ = *program;
        gl.glCreateTextures(GL_TEXTURE_2D, 1, &texture_);
        gl.glTextureStorage2D(texture_, 1, GL_RGBA32F, grid, grid);
        gl.glCreateFramebuffers(1, &framebuffer_);
        gl.glNamedFramebufferTexture(framebuffer_, GL_COLOR_ATTACHMENT0, texture_, 0);
        gl.glCreateVertexArrays(1, &vertex_array_);
    }
    void TearDown() override {
        if (!context_) return;
        auto& gl = context_->gl();
        gl.glDeleteProgram(program_);
        gl.glDeleteTextures(1, &texture_);
        gl.glDeleteFramebuffers(1, &framebuffer_);
        gl.glDeleteVertexArrays(1, &vertex_array_);
    }

    // Renders probe `probe` and compares every pixel with `cpu(x, y)` per channel.
    void compare(int probe, const std::function<glm::dvec3(double, double)>& cpu, double relative = 1e-3,
                 double absolute = 1e-6) {
        auto& gl = context_->gl();
        gl.glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
        gl.glViewport(0, 0, grid, grid);
        gl.glUseProgram(program_);
        gl.glUniform1i(gl.glGetUniformLocation(program_, "probe"), probe);
        gl.glUniform2f(gl.glGetUniformLocation(program_, "size"), grid, grid);
        const glm::vec3 sigma_a(material.enamel.sigma_a), sigma_s(material.enamel.sigma_s);
        gl.glUniform3fv(gl.glGetUniformLocation(program_, "sigmaA"), 1, &sigma_a.x);
        gl.glUniform3fv(gl.glGetUniformLocation(program_, "sigmaS"), 1, &sigma_s.x);
        gl.glUniform1f(gl.glGetUniformLocation(program_, "g"), static_cast<float>(material.enamel.g));
        gl.glBindVertexArray(vertex_array_);
        gl.glDrawArrays(GL_TRIANGLES, 0, 3);
        std::vector<float> pixels(grid * grid * 4);
        gl.glGetTextureImage(texture_, 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(pixels.size() * sizeof(float)), pixels.data());
        int failures = 0;
        double worst = 0.0;
        for (int row = 0; row < grid; ++row)
            for (int column = 0; column < grid; ++column) {
                const double x = (column + 0.5) / grid, y = (row + 0.5) / grid;
                const glm::dvec3 expected = cpu(x, y);
                for (int c = 0; c < 3; ++c) {
                    const double got = pixels[(row * grid + column) * 4 + c];
                    const double error = std::abs(got - expected[c]);
                    const double allowed = relative * std::abs(expected[c]) + absolute;
                    worst = std::max(worst, error / (std::abs(expected[c]) + absolute));
                    if (error > allowed && failures++ < 5)
                        ADD_FAILURE() << "probe " << probe << " at x=" << x << " y=" << y << " channel " << c << ": GPU " << got
                                      << ", CPU " << expected[c];
                }
            }
        RecordProperty("probe" + std::to_string(probe) + "_worst_relative_error", std::to_string(worst));
    }

    std::unique_ptr<OffscreenContext> context_;
    unsigned program_ = 0, texture_ = 0, framebuffer_ = 0, vertex_array_ = 0;
};

glm::dvec3 perChannel(const std::function<double(int)>& f) { return {f(0), f(1), f(2)}; }
SlabMedium enamelChannel(int c) { return {material.enamel.sigma_a[c], material.enamel.sigma_s[c], material.enamel.g}; }
}  // namespace

TEST_F(ShaderOpticsTest, Fresnel) {
    compare(0, [](double x, double y) { return glm::dvec3(fresnelReflectance(x, 1.0, 1.0 + y)); });
    compare(1, [](double x, double y) { return glm::dvec3(fresnelReflectance(x, 1.0 + y, 1.0)); });
    // Near the critical angle cos_t = sqrt(1 - sin^2) loses digits in float: 1e-7 in sin^2 is
    // 1e-5 in a cosine of 0.008. Allow that much absolutely.
    compare(7, [](double x, double y) { return glm::dvec3(refractedCosine(x, 1.0 + 0.7 * y, 1.63)); }, 1e-3, 2e-5);
    compare(9, [](double x, double y) { return glm::dvec3(roughTransmittance(x, 1.33, 1.63, 1.0 + y)); });
}

TEST_F(ShaderOpticsTest, HenyeyGreenstein) {
    compare(2, [](double x, double y) { return glm::dvec3(henyeyGreenstein(2.0 * x - 1.0, 0.98 * y)); });
    compare(8, [](double x, double) { return glm::dvec3(henyeyGreensteinForwardFraction(0.98 * x)); });
}

TEST_F(ShaderOpticsTest, SingleScatteringInAndOut) {
    compare(3, [](double x, double y) {
        return perChannel([&](int c) { return outwardSingleScattering(0.9, 0.8, enamelChannel(c), 3.0 * y, x, 0.3 + 0.7 * y, -0.4); });
    });
    compare(4, [](double x, double y) {
        return perChannel([&](int c) { return inwardSingleScattering(0.9, 0.8, enamelChannel(c), 0.5 + y, x, 0.25 + 0.75 * y, 0.6); });
    }, 2e-3, 1e-7);
}

TEST_F(ShaderOpticsTest, KubelkaMunk) {
    auto layer = [](double x, double y, int c) {
        const double sigma_a = material.enamel.sigma_a[c] * (0.2 + 2.0 * x);
        return kubelkaMunkLayer(kubelkaMunkK(sigma_a), kubelkaMunkS(sigma_a, material.enamel.sigma_s[c], material.enamel.g),
                                0.05 + 3.0 * y);
    };
    compare(5, [&](double x, double y) { return perChannel([&](int c) { return layer(x, y, c).reflectance; }); });
    compare(6, [&](double x, double y) { return perChannel([&](int c) { return layer(x, y, c).transmittance; }); });
}

TEST_F(ShaderOpticsTest, PlainSurfacesOfGingivaAndCastBases) {
    compare(10, [](double x, double y) {
        return plainSurfaceRadiance({{0.52, 0.17, 0.17}, 1.3 + 0.3 * y, y}, x, {0.8, 0.6, 0.4}, {2.0, 1.5, 1.0});
    });
}
