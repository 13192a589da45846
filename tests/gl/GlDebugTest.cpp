// The driver's own error reports (KHR_debug, on in every GL test): the whole pipeline, every
// pass and every output, makes no GL error, and an error, when there is one, is reported.
#include "RenderFixture.h"

#include "opal/render/GlDebugOutput.h"

#include <QOpenGLFunctions_4_5_Core>

using namespace opal;
using namespace opal::test;

class GlDebugTest : public RenderFixture {};

TEST_F(GlDebugTest, TheWholePipelineMakesNoGlError) {
    ASSERT_TRUE(glDebugRequested());
    loadSample(sampleMolar());
    const int before = glErrorsReported();
    for (const char* output : {"display", "radiance", "aov.dentine_multiple", "enamel.map", "thickness"}) {
        const FloatImage image = render(output, 160, 120);
        EXPECT_EQ(image.width, 160) << output;
    }
    FrameSettings transparent;
    transparent.transparent_background = true;
    transparent.shading_terms = SalivaReflection | DentineMultipleScattering;
    render("display", 96, 64, transparent);
    EXPECT_EQ(glErrorsReported(), before) << "see the opal.gl messages above";
}

TEST_F(GlDebugTest, AGlErrorIsReportedWhenItHappens) {
    const int before = glErrorsReported();
    context_->gl().glBindTexture(0x1234, 0);  // not a texture target: GL_INVALID_ENUM
    EXPECT_EQ(glErrorsReported(), before + 1);
    while (context_->gl().glGetError() != 0) {}
}
