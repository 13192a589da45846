// The environment prefilter on the GPU against sums over the map on the CPU.

#include "TestPaths.h"

#include "opal/app/SceneLoading.h"
#include "opal/render/GpuScene.h"
#include "opal/render/OffscreenContext.h"
#include "opal/render/ShaderLibrary.h"

#include <QOpenGLFunctions_4_5_Core>

#include <glm/trigonometric.hpp>

#include <gtest/gtest.h>

using namespace opal;

namespace {
std::vector<float> readLevel(QOpenGLFunctions_4_5_Core& gl, unsigned texture, int level, int& width, int& height) {
    gl.glGetTextureLevelParameteriv(texture, level, GL_TEXTURE_WIDTH, &width);
    gl.glGetTextureLevelParameteriv(texture, level, GL_TEXTURE_HEIGHT, &height);
    std::vector<float> pixels(static_cast<std::size_t>(width) * height * 4);
    gl.glGetTextureImage(texture, level, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(pixels.size() * sizeof(float)), pixels.data());
    return pixels;
}
}  // namespace

TEST(EnvironmentPrefilter, IrradianceMatchesTheSumOverTheMap) {
    auto context = OffscreenContext::create();
    ASSERT_TRUE(context) << context.error();
    auto& gl = (*context)->gl();
    PluginRegistry plugins;
    plugins.discover({test::pluginDir()});
    auto environment = loadEnvironment(plugins, test::sourceDir() / "resources" / "envmaps" / "studio.exr");
    ASSERT_TRUE(environment) << environment.error();
    GpuEnvironment gpu;
    ASSERT_TRUE(gpu.update(gl, *environment, ShaderLibrary()));
    int width = 0, height = 0;
    const auto irradiance = readLevel(gl, gpu.irradianceTexture(), 0, width, height);
    ASSERT_EQ(width, 64);
    ASSERT_EQ(height, 32);
    // Texel (x, y), row 0 at the top of the map (+Y), stands for the direction at its centre.
    double worst = 0.0;
    for (const auto& [x, y] : {std::pair{5, 3}, std::pair{20, 10}, std::pair{33, 16}, std::pair{48, 22}, std::pair{60, 29},
                              std::pair{12, 27}}) {
        const glm::vec3 n = equirectToDirection({(x + 0.5f) / width, (y + 0.5f) / height});
        const glm::vec3 expected = irradianceAt(*environment->image, n);
        const int row = y;  // texture row 0 holds the map's top row
        for (int c = 0; c < 3; ++c) {
            const double got = irradiance[(static_cast<std::size_t>(row) * width + x) * 4 + c];
            worst = std::max(worst, std::abs(got / expected[c] - 1.0));
            EXPECT_NEAR(got / expected[c], 1.0, 0.03) << "texel " << x << "," << y << " channel " << c;
        }
    }
    RecordProperty("irradiance_worst_relative_error", std::to_string(worst));
    gpu.release();
}

TEST(EnvironmentPrefilter, GlossyLevelsConserveEnergyAndAreFastForA2KMap) {
    auto context = OffscreenContext::create();
    ASSERT_TRUE(context) << context.error();
    auto& gl = (*context)->gl();
    // A 2048x1024 map of uniform grey: every lobe of it is the same grey, so each glossy level
    // must stay at 0.5 wherever it is read (energy kept, nothing lost at the poles or the seam).
    auto image = std::make_shared<EnvironmentImage>();
    image->width = 2048;
    image->height = 1024;
    image->rgb.assign(static_cast<std::size_t>(image->width) * image->height * 3, 0.5f);
    Environment environment;
    environment.image = image;
    GpuEnvironment gpu;
    ASSERT_TRUE(gpu.update(gl, environment, ShaderLibrary()));
    RecordProperty("prefilter_2k_ms", std::to_string(gpu.prefilterMs()));
    EXPECT_LT(gpu.prefilterMs(), 5000.0) << "a budget for llvmpipe on two cores; a GPU takes milliseconds";
    for (int level = 1; level < gpu.levels(); level += 2) {
        int width = 0, height = 0;
        const auto pixels = readLevel(gl, gpu.radianceTexture(), level, width, height);
        double sum = 0.0, low = 1e9, high = -1e9;
        for (int i = 0; i < width * height; ++i) {
            const double v = pixels[i * 4 + 1];
            sum += v, low = std::min(low, v), high = std::max(high, v);
        }
        EXPECT_NEAR(sum / (width * height), 0.5, 0.005) << "level " << level;
        EXPECT_NEAR(low, 0.5, 0.01) << "level " << level;
        EXPECT_NEAR(high, 0.5, 0.01) << "level " << level;
    }
    EXPECT_DOUBLE_EQ(GpuEnvironment::phongExponentOfLevel(1), 4096.0);
    gpu.release();
}

TEST(EnvironmentOrientation, FollowsThePathTracersConventionAndRotatesAboutY) {
    // A map whose colour is its own (u, v): looking along +Z must find the centre (0.5, 0.5),
    // +X a quarter of the width (0.25), -Z the seam (u = 0), +Y the top row (v = 0).
    auto context = OffscreenContext::create();
    ASSERT_TRUE(context) << context.error();
    auto& gl = (*context)->gl();
    auto image = std::make_shared<EnvironmentImage>();
    image->width = 256;
    image->height = 128;
    image->rgb.resize(256 * 128 * 3);
    for (int y = 0; y < 128; ++y)
        for (int x = 0; x < 256; ++x) {
            float* p = &image->rgb[(y * 256 + x) * 3];
            p[0] = (x + 0.5f) / 256.f, p[1] = (y + 0.5f) / 128.f, p[2] = 0.25f;
        }
    Environment environment;
    environment.image = image;
    GpuEnvironment gpu;
    ASSERT_TRUE(gpu.update(gl, environment, ShaderLibrary()));
    ShaderLibrary shaders;
    shaders.addSearchDirectory(test::sourceDir() / "tests" / "gl" / "shaders");
    auto program = shaders.buildProgram(gl, "fullscreen.vert", "environment_probe.frag");
    ASSERT_TRUE(program) << program.error();
    unsigned texture = 0, framebuffer = 0, vertex_array = 0;
    gl.glCreateTextures(GL_TEXTURE_2D, 1, &texture);
    gl.glTextureStorage2D(texture, 1, GL_RGBA32F, 6, 1);
    gl.glCreateFramebuffers(1, &framebuffer);
    gl.glNamedFramebufferTexture(framebuffer, GL_COLOR_ATTACHMENT0, texture, 0);
    gl.glCreateVertexArrays(1, &vertex_array);
    auto lookUp = [&](float rotation_degrees) {
        gl.glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
        gl.glViewport(0, 0, 6, 1);
        gl.glUseProgram(*program);
        gl.glBindTextureUnit(8, gpu.radianceTexture());
        gl.glTextureParameteri(gpu.radianceTexture(), GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
        gl.glUniform1f(gl.glGetUniformLocation(*program, "opalEnvironmentRotation"), glm::radians(rotation_degrees));
        gl.glBindVertexArray(vertex_array);
        gl.glDrawArrays(GL_TRIANGLES, 0, 3);
        std::vector<float> pixels(6 * 4);
        gl.glGetTextureImage(texture, 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(pixels.size() * sizeof(float)), pixels.data());
        return pixels;
    };
    const auto straight = lookUp(0.f);
    const float tolerance = 1.0f / 256.f;
    EXPECT_NEAR(straight[0 * 4 + 0], 0.5f, tolerance);   // +Z: the centre
    EXPECT_NEAR(straight[0 * 4 + 1], 0.5f, tolerance);
    EXPECT_NEAR(straight[1 * 4 + 0], 0.25f, tolerance);  // +X: a quarter of the width
    EXPECT_NEAR(straight[3 * 4 + 0], 0.75f, tolerance);  // -X
    EXPECT_NEAR(straight[2 * 4 + 0], std::atan2(0.1f, 1.0f) / (2.f * 3.14159265f), tolerance);  // beside -Z: by the seam
    EXPECT_LT(straight[4 * 4 + 1], 0.02f);   // +Y: the top row
    EXPECT_GT(straight[5 * 4 + 1], 0.98f);   // -Y: the bottom row
    // Turned by 90 degrees about +Y, what lit the scene from +Z lights it from +X.
    const auto turned = lookUp(90.f);
    EXPECT_NEAR(turned[1 * 4 + 0], straight[0 * 4 + 0], tolerance);
    EXPECT_NEAR(turned[1 * 4 + 1], straight[0 * 4 + 1], tolerance);
    gl.glDeleteTextures(1, &texture);
    gl.glDeleteFramebuffers(1, &framebuffer);
    gl.glDeleteVertexArrays(1, &vertex_array);
    gl.glDeleteProgram(*program);
    gpu.release();
}
