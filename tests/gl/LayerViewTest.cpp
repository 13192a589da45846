// The layer views against their CPU twins, pixel by pixel, from the very textures the frame has:
// the enamel thickness map and a shading term alone, and the split that leaves the left half.

#include "RenderFixture.h"

#include "opal/mesh/MeshGeometry.h"
#include "opal/render/LayerView.h"
#include "opal/render/ToneMap.h"

#include <QOpenGLFunctions_4_5_Core>

#include <glm/geometric.hpp>

#include <OpenMesh/Core/IO/MeshIO.hh>

#include <glm/gtc/constants.hpp>

#include <cmath>
#include <filesystem>

#include <unistd.h>

using namespace opal;
using namespace opal::test;

namespace {
constexpr int width = 160, height = 120;

float srgbEncode(float linear) {
    const float c = std::clamp(linear, 0.0f, 1.0f);
    return c < 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}
}  // namespace

class LayerViewTest : public RenderFixture {
protected:
    void SetUp() override {
        RenderFixture::SetUp();
        loadSample(sampleMolar());
        auto& gl = context_->gl();
        auto renderer = createRenderer(gl, plugins_);
        ASSERT_TRUE(renderer) << renderer.error();
        renderer_ = std::move(renderer).value();
        ASSERT_TRUE(renderer_->render(scene_, width, height, FrameSettings{}));
        ASSERT_TRUE(presenter_.initialise(gl, ShaderLibrary()));
        gl.glCreateTextures(GL_TEXTURE_2D, 1, &target_);
        gl.glTextureStorage2D(target_, 1, GL_RGBA32F, width, height);
        gl.glCreateFramebuffers(1, &framebuffer_);
        gl.glNamedFramebufferTexture(framebuffer_, GL_COLOR_ATTACHMENT0, target_, 0);
    }
    void TearDown() override {
        auto& gl = context_->gl();
        presenter_.release(gl);
        gl.glDeleteFramebuffers(1, &framebuffer_);
        gl.glDeleteTextures(1, &target_);
        if (renderer_) renderer_->release();
    }
    // The view drawn over a cleared target; pixel (x, y) of the result, top row first.
    std::vector<float> present(const LayerViewChoice& choice, int x_begin = 0) {
        auto& gl = context_->gl();
        const float clear[4] = {0.25f, 0.5f, 0.75f, 1.0f};
        gl.glClearNamedFramebufferfv(framebuffer_, GL_COLOR, 0, clear);
        presenter_.draw(gl, *renderer_, choice, glm::vec3(scene_.camera.eye()), scene_.environment.exposure_stops,
                        framebuffer_, width, height, x_begin);
        std::vector<float> bottom_up(std::size_t(width) * height * 4);
        gl.glGetTextureImage(target_, 0, GL_RGBA, GL_FLOAT, GLsizei(bottom_up.size() * sizeof(float)), bottom_up.data());
        std::vector<float> top_down(bottom_up.size());
        for (int y = 0; y < height; ++y)
            std::copy_n(&bottom_up[std::size_t(height - 1 - y) * width * 4], width * 4, &top_down[std::size_t(y) * width * 4]);
        return top_down;
    }
    FloatImage read(const std::string& name) {
        auto image = renderer_->read(name);
        EXPECT_TRUE(image) << image.error();
        return image ? std::move(image).value() : FloatImage{};
    }

    std::unique_ptr<Renderer> renderer_;
    LayerViewPresenter presenter_;
    unsigned target_ = 0, framebuffer_ = 0;
};

TEST_F(LayerViewTest, TheThicknessMapIsTheEnamelDepthAlongTheViewOnTheColourScale) {
    const LayerViewChoice choice{LayerView::EnamelThickness, {}, 2.5, false};
    const std::vector<float> shown = present(choice);
    const FloatImage front = read("enamel.front.position"), dentine = read("dentine.front.position"),
                     thickness = read("thickness");
    std::size_t covered = 0, under_dentine = 0;
    double worst = 0.0, thinnest = 1e9, thickest = 0.0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            if (front.at(x, y, 3) < 0.5f) continue;
            ++covered;
            const bool has_dentine = dentine.at(x, y, 3) >= 0.5f;
            under_dentine += has_dentine;
            const double enamel = has_dentine ? glm::length(glm::dvec3(front.at(x, y, 0), front.at(x, y, 1), front.at(x, y, 2)) -
                                                            glm::dvec3(dentine.at(x, y, 0), dentine.at(x, y, 1), dentine.at(x, y, 2)))
                                              : thickness.at(x, y, 0);
            thinnest = std::min(thinnest, enamel);
            thickest = std::max(thickest, enamel);
            const glm::vec3 expected = viridis(enamel / choice.thickness_range_mm);
            for (int c = 0; c < 3; ++c)
                worst = std::max(worst, double(std::abs(shown[(std::size_t(y) * width + x) * 4 + c] - expected[c])));
        }
    ASSERT_GT(covered, 2000u);
    EXPECT_GT(under_dentine, covered / 2) << "most of the crown has dentine under its enamel";
    EXPECT_LT(worst, 2e-3) << "the map should be the CPU colour scale of the enamel depth";
    EXPECT_LT(thinnest, 0.5);  // the scale spans real variation, thin cervical to thick cusps
    EXPECT_GT(thickest, 1.5);
}

TEST_F(LayerViewTest, ATermAloneIsItsRadianceToneMappedAndEncoded) {
    const std::vector<float> shown = present({LayerView::Term, "enamel_multiple", 3.0, false});
    const FloatImage term = read("aov.enamel_multiple"), front = read("enamel.front.position");
    const float exposure = float(std::exp2(scene_.environment.exposure_stops));
    double worst = 0.0, brightest = 0.0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            if (front.at(x, y, 3) < 0.5f) continue;
            const glm::vec3 mapped = toneMap(exposure * glm::vec3(term.at(x, y, 0), term.at(x, y, 1), term.at(x, y, 2)));
            for (int c = 0; c < 3; ++c) {
                const float expected = srgbEncode(mapped[c]);
                brightest = std::max(brightest, double(expected));
                worst = std::max(worst, double(std::abs(shown[(std::size_t(y) * width + x) * 4 + c] - expected)));
            }
        }
    EXPECT_GT(brightest, 0.05) << "the enamel's own scattering should be visible alone";
    EXPECT_LT(worst, 2e-3);
}

TEST_F(LayerViewTest, ASplitViewLeavesTheLeftHalfToTheRealisticImage) {
    const std::vector<float> shown = present({LayerView::PlainShading, {}, 3.0, true}, width / 2);
    std::size_t right_changed = 0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const float* p = &shown[(std::size_t(y) * width + x) * 4];
            const bool untouched = p[0] == 0.25f && p[1] == 0.5f && p[2] == 0.75f;
            if (x < width / 2) ASSERT_TRUE(untouched) << "left pixel " << x << "," << y << " was drawn over";
            else right_changed += !untouched;
        }
    EXPECT_EQ(right_changed, std::size_t(width / 2) * height) << "the right half is all layer view (teeth and background)";
}

// The scan's colours and labels: the enamel's colour target holds each face's label (the
// majority around each vertex), and the view is that colour under the plain shading.
TEST_F(LayerViewTest, TheLabelViewShowsEachFacesLabelUnderPlainShading) {
    // Label the half of the molar on the camera's right in red, the rest in the gingiva's pink.
    Tooth& tooth = scene_.teeth.front();
    ToothMesh labelled = tooth.enamel();
    const glm::dvec3 right = glm::normalize(glm::cross(scene_.camera.target() - scene_.camera.eye(), scene_.camera.up()));
    const glm::dvec3 middle = tooth.barycentre();
    const OpenMesh::Vec4uc red(230, 25, 75, 255), pink(214, 140, 140, 255);
    for (const auto f : labelled.faces()) {
        glm::dvec3 centroid(0.0);
        for (const auto v : labelled.fv_range(f)) centroid += toGlm(labelled.point(v)) / 3.0;
        labelled.set_color(f, glm::dot(centroid - middle, right) > 0.0 ? red : pink);
    }
    Tooth painted = tooth.withEnamel(std::make_shared<const ToothMesh>(std::move(labelled)));
    painted.setDentine(tooth.dentineShared(), tooth.dentineCorrespondence());
    painted.setColourFlags(false, true);
    tooth = std::move(painted);
    ASSERT_TRUE(renderer_->render(scene_, width, height, FrameSettings{}));

    const std::vector<float> shown = present({LayerView::SurfaceColour, {}, 3.0, false});
    const FloatImage colour = read("enamel.front.colour"), normal = read("enamel.front.normal"),
                     front = read("enamel.front.position");
    const auto decode = [](float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); };
    std::size_t red_left = 0, red_right = 0, covered = 0;
    double worst = 0.0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            if (front.at(x, y, 3) < 0.5f) continue;
            ++covered;
            const bool is_red = std::abs(colour.at(x, y, 0) - 230.f / 255.f) < 0.01f && std::abs(colour.at(x, y, 1) - 25.f / 255.f) < 0.01f;
            (x < width / 2 ? red_left : red_right) += is_red;
            const glm::vec3 p(front.at(x, y, 0), front.at(x, y, 1), front.at(x, y, 2));
            const glm::vec3 n = glm::normalize(glm::vec3(normal.at(x, y, 0), normal.at(x, y, 1), normal.at(x, y, 2)));
            const float lambert = std::abs(glm::dot(n, glm::normalize(glm::vec3(scene_.camera.eye()) - p)));
            for (int c = 0; c < 3; ++c) {
                const float expected = srgbEncode(decode(colour.at(x, y, c)) * (0.08f + 0.72f * lambert));
                worst = std::max(worst, double(std::abs(shown[(std::size_t(y) * width + x) * 4 + c] - expected)));
            }
        }
    ASSERT_GT(covered, 2000u);
    EXPECT_GT(red_right, 20 * (red_left + 1)) << "the label is on the half it was painted on";
    EXPECT_GT(red_right, covered / 4);
    EXPECT_LT(worst, 3e-3);
}

namespace {
// A bowl: the outer and inner halves of two spheres (radii `outer` and `inner`, the opening
// towards -z) joined by a flat ring at their rim, one closed surface wound outwards. Written as a
// PLY for the importer.
std::filesystem::path writeBowl(double outer, double inner, int rings, int segments) {
    ToothMesh mesh;
    std::vector<std::vector<ToothMesh::VertexHandle>> outer_rings, inner_rings;
    const auto pole_out = mesh.add_vertex({0.f, 0.f, float(outer)}), pole_in = mesh.add_vertex({0.f, 0.f, float(inner)});
    for (int i = 1; i <= rings; ++i) {
        const double theta = 0.5 * glm::pi<double>() * i / rings;
        std::vector<ToothMesh::VertexHandle> o, n;
        for (int j = 0; j < segments; ++j) {
            const double phi = 2.0 * glm::pi<double>() * j / segments;
            const glm::dvec3 d(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
            o.push_back(mesh.add_vertex(ToothMesh::Point(float(outer * d.x), float(outer * d.y), float(outer * d.z))));
            n.push_back(mesh.add_vertex(ToothMesh::Point(float(inner * d.x), float(inner * d.y), float(inner * d.z))));
        }
        outer_rings.push_back(o);
        inner_rings.push_back(n);
    }
    for (int j = 0; j < segments; ++j) {
        const int k = (j + 1) % segments;
        mesh.add_face(pole_out, outer_rings[0][j], outer_rings[0][k]);
        mesh.add_face(pole_in, inner_rings[0][k], inner_rings[0][j]);
        for (int i = 0; i + 1 < rings; ++i) {
            mesh.add_face(outer_rings[i][j], outer_rings[i + 1][j], outer_rings[i + 1][k]);
            mesh.add_face(outer_rings[i][j], outer_rings[i + 1][k], outer_rings[i][k]);
            mesh.add_face(inner_rings[i][j], inner_rings[i + 1][k], inner_rings[i + 1][j]);
            mesh.add_face(inner_rings[i][j], inner_rings[i][k], inner_rings[i + 1][k]);
        }
        const auto& o = outer_rings.back();
        const auto& n = inner_rings.back();
        mesh.add_face(o[j], n[j], n[k]);
        mesh.add_face(o[j], n[k], o[k]);
    }
    const std::filesystem::path file = std::filesystem::temp_directory_path() / ("opal-bowl-" + std::to_string(::getpid()) + ".ply");
    EXPECT_TRUE(OpenMesh::IO::write_mesh(mesh, file.string()));
    return file;
}
}  // namespace

class WallThicknessTest : public RenderFixture {};

TEST_F(WallThicknessTest, TheWallMapOfAShellOfKnownThicknessReadsItsThickness) {
    // A bowl 1 mm thick (radii 5 and 4 mm), seen from above its dome: every point of the dome
    // has the other wall 1 mm behind it.
    const std::filesystem::path bowl = writeBowl(5.0, 4.0, 40, 120);
    loadSample(bowl);
    std::filesystem::remove(bowl);
    scene_.camera.lookAt({0.0, 0.0, 40.0}, glm::dvec3(0.0), {0.0, 1.0, 0.0});  // down -z onto the dome
    auto& gl = context_->gl();
    auto renderer = createRenderer(gl, plugins_);
    ASSERT_TRUE(renderer) << renderer.error();
    ASSERT_TRUE((*renderer)->render(scene_, width, height, FrameSettings{}));
    auto chords = (*renderer)->read("enamel.front.chord");
    auto front = (*renderer)->read("enamel.front.position");
    ASSERT_TRUE(chords && front);
    int dome = 0;
    double worst = 0.0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            if (front->at(x, y, 3) < 0.5f) continue;
            const glm::dvec3 p(front->at(x, y, 0), front->at(x, y, 1), front->at(x, y, 2));
            if (p.z < 5.0 * std::cos(glm::pi<double>() / 3.0)) continue;  // the dome, away from the rim
            ++dome;
            worst = std::max(worst, std::abs(double(chords->at(x, y, 0)) - 1.0));
        }
    ASSERT_GT(dome, 2000);
    EXPECT_LT(worst, 0.02) << "the wall map within 2% of the wall";
    const auto thinnest = (*renderer)->thinnestWall();
    ASSERT_TRUE(thinnest);
    EXPECT_NEAR(thinnest->mm, 1.0, 0.02);

    // Shown: the colour scale at 1 mm, or red where the minimal wall is thicker than that.
    LayerViewPresenter presenter;
    ASSERT_TRUE(presenter.initialise(gl, ShaderLibrary()));
    unsigned target = 0, framebuffer = 0;
    gl.glCreateTextures(GL_TEXTURE_2D, 1, &target);
    gl.glTextureStorage2D(target, 1, GL_RGBA32F, width, height);
    gl.glCreateFramebuffers(1, &framebuffer);
    gl.glNamedFramebufferTexture(framebuffer, GL_COLOR_ATTACHMENT0, target, 0);
    auto centre = [&](double minimum) {
        LayerViewChoice choice{LayerView::WallThickness, {}, 3.0, false};
        choice.wall_minimum_mm = minimum;
        presenter.draw(gl, **renderer, choice, glm::vec3(scene_.camera.eye()), 0.0, framebuffer, width, height, 0);
        std::vector<float> pixels(std::size_t(width) * height * 4);
        gl.glGetTextureImage(target, 0, GL_RGBA, GL_FLOAT, GLsizei(pixels.size() * sizeof(float)), pixels.data());
        const std::size_t at = (std::size_t(height / 2) * width + width / 2) * 4;
        return glm::vec3(pixels[at], pixels[at + 1], pixels[at + 2]);
    };
    const glm::vec3 on_scale = centre(0.5), red = centre(1.5);
    const glm::vec3 expected = viridis(1.0 / 3.0);
    EXPECT_NEAR(on_scale.r, expected.r, 0.02);
    EXPECT_NEAR(on_scale.g, expected.g, 0.02);
    EXPECT_NEAR(on_scale.b, expected.b, 0.02);
    EXPECT_GT(red.r, 0.8f);
    EXPECT_LT(red.g, 0.15f);
    presenter.release(gl);
    gl.glDeleteFramebuffers(1, &framebuffer);
    gl.glDeleteTextures(1, &target);
    (*renderer)->release();
}
