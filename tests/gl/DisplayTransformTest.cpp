// Every display and view of every display-transform plugin: the GLSL the plugin hands the display
// pass, rendered into a float texture, against the plugin's CPU transform (for OpenColorIO, its
// CPU processor), within 1e-3.

#include "TestPaths.h"

#include "opal/plugin/DisplayTransform.h"
#include "opal/plugin/PluginRegistry.h"
#include "opal/render/OffscreenContext.h"
#include "opal/render/ShaderLibrary.h"

#include <QOpenGLFunctions_4_5_Core>

#include <gtest/gtest.h>

#include <set>

using namespace opal;

namespace {
constexpr int grid = 32;
}

TEST(DisplayTransformShaders, MatchTheirCpuTransformsForEveryDisplayAndView) {
    auto context = OffscreenContext::create();
    ASSERT_TRUE(context) << context.error();
    auto& gl = (*context)->gl();
    PluginRegistry plugins;
    plugins.discover({test::pluginDir()});
    ASSERT_GE(plugins.displayTransforms().size(), 2u) << plugins.report();

    unsigned texture = 0, framebuffer = 0, vertex_array = 0;
    gl.glCreateTextures(GL_TEXTURE_2D, 1, &texture);
    gl.glTextureStorage2D(texture, 1, GL_RGBA32F, grid, grid);
    gl.glCreateFramebuffers(1, &framebuffer);
    gl.glNamedFramebufferTexture(framebuffer, GL_COLOR_ATTACHMENT0, texture, 0);
    gl.glCreateVertexArrays(1, &vertex_array);

    std::set<std::string> seen;
    for (const DisplayTransform* transform : plugins.displayTransforms()) {
        for (const std::string& display : transform->displays()) {
            for (const std::string& view : transform->views(display)) {
                SCOPED_TRACE(plugins.idOf(transform) + ": " + display + " / " + view);
                seen.insert(display + " / " + view);
                auto shader = transform->shader(display, view);
                ASSERT_TRUE(shader) << shader.error();
                ShaderLibrary shaders;
                shaders.addSearchDirectory(test::sourceDir() / "tests" / "gl" / "shaders");
                shaders.setGeneratedFile("display_transform.glsl", shader->glsl);
                auto program = shaders.buildProgram(gl, "fullscreen.vert", "display_probe.frag");
                ASSERT_TRUE(program) << program.error();
                gl.glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
                gl.glViewport(0, 0, grid, grid);
                gl.glUseProgram(*program);
                gl.glUniform2f(gl.glGetUniformLocation(*program, "size"), grid, grid);
                gl.glBindVertexArray(vertex_array);
                gl.glDrawArrays(GL_TRIANGLES, 0, 3);
                std::vector<float> pixels(grid * grid * 4);
                gl.glGetTextureImage(texture, 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(pixels.size() * sizeof(float)),
                                     pixels.data());
                gl.glDeleteProgram(*program);
                int failures = 0;
                for (int row = 0; row < grid; ++row)
                    for (int column = 0; column < grid; ++column) {
                        glm::vec3 linear(4.f * (column + 0.5f) / grid, 4.f * (row + 0.5f) / grid, 0.f);
                        linear.b = 0.5f * (linear.r + linear.g);
                        const glm::vec3 expected = transform->apply(display, view, linear);
                        for (int c = 0; c < 3; ++c) {
                            const float got = pixels[(row * grid + column) * 4 + c];
                            if (std::abs(got - expected[c]) > 1e-3f && failures++ < 3)
                                ADD_FAILURE() << "linear " << linear[0] << "," << linear[1] << "," << linear[2] << " channel "
                                              << c << ": GPU " << got << ", CPU " << expected[c];
                        }
                    }
            }
        }
    }
    // Opal's own OpenColorIO config offers these; the sRGB plugin adds its own sRGB / Standard.
    for (const char* expected : {"sRGB / Standard", "sRGB / Filmic", "Display P3 / Standard", "Display P3 / Filmic",
                                 "Rec.709 / Standard", "Rec.709 / Filmic"})
        EXPECT_TRUE(seen.count(expected)) << expected;
    gl.glDeleteTextures(1, &texture);
    gl.glDeleteFramebuffers(1, &framebuffer);
    gl.glDeleteVertexArrays(1, &vertex_array);
}

TEST(DisplayTransformShaders, OpalsOcioConfigEncodesLikeTheStandards) {
    PluginRegistry plugins;
    plugins.discover({test::pluginDir()});
    const DisplayTransform* ocio = nullptr;
    for (const DisplayTransform* t : plugins.displayTransforms())
        if (plugins.idOf(t) == "org.opal.display.opencolorio") ocio = t;
    ASSERT_NE(ocio, nullptr) << plugins.report();
    // sRGB: 0.18 -> 0.4613561, 0.5 -> 0.7353570, 1 -> 1 (IEC 61966-2-1).
    EXPECT_NEAR(ocio->apply("sRGB", "Standard", glm::vec3(0.18f)).g, 0.4613561f, 2e-5f);
    EXPECT_NEAR(ocio->apply("sRGB", "Standard", glm::vec3(0.5f)).r, 0.7353570f, 2e-5f);
    EXPECT_NEAR(ocio->apply("sRGB", "Standard", glm::vec3(1.0f)).b, 1.0f, 2e-5f);
    // Rec.709 display (BT.1886, gamma 2.4): 0.18 -> 0.18^(1/2.4).
    EXPECT_NEAR(ocio->apply("Rec.709", "Standard", glm::vec3(0.18f)).g, std::pow(0.18f, 1.f / 2.4f), 2e-4f);
    // Display P3 shares white and transfer with sRGB: grey maps the same; pure Rec.709 red is
    // inside P3, so less than full red there.
    EXPECT_NEAR(ocio->apply("Display P3", "Standard", glm::vec3(0.5f)).g, 0.7353570f, 2e-4f);
    EXPECT_LT(ocio->apply("Display P3", "Standard", glm::vec3(1.f, 0.f, 0.f)).r, 0.95f);
    // Filmic rolls highlights off instead of clipping: brighter input, brighter (not clipped) output.
    const float filmic_4 = ocio->apply("sRGB", "Filmic", glm::vec3(4.f)).g, filmic_8 = ocio->apply("sRGB", "Filmic", glm::vec3(8.f)).g;
    EXPECT_LT(filmic_4, filmic_8);
    EXPECT_LT(filmic_8, 1.0f);
}
