#pragma once

#include "opal/plugin/RenderPassPlugin.h"
#include "opal/optics/LayeredTransportTable.h"
#include "opal/render/ShaderPass.h"

#include <QObject>

#include <cstdint>
#include <array>
#include <memory>
#include <vector>

namespace opal::passes {

// Pass 2 of the paper (section 3): reads the layer textures of pass 1 and the prefiltered
// environment and writes the radiance of the teeth, with each term also in a texture of its
// own ("aov.<term>") so that it can be looked at alone. The dentine kernel's taps and weights
// are derived on the CPU from the dipole of the current dentine coefficients every frame
// (optics/ScatteringKernel.h): they change only with the material, and cost microseconds.
class ToothShadingPass final : public ShaderPass {
public:
    ToothShadingPass() : ShaderPass("fullscreen.vert", "tooth_shading.frag") {}

private:
    PassDeclaration doDeclare() const override;
    void doExecute(FrameContext& frame) override;
    void releaseResources(QOpenGLFunctions_4_5_Core& gl) override;
    // The paper's precomputed diffuse reflectance texture: Rd(r) of the dentine, remade only
    // when the coefficients change.
    void updateProfile(QOpenGLFunctions_4_5_Core& gl, const Material& material, double radius_mm);
    void updateRoles(QOpenGLFunctions_4_5_Core& gl, const Scene& scene);

    // enamelTransport() of optics/EnamelTransport.h by path length, remade with the material.
    void updateTransportTable(QOpenGLFunctions_4_5_Core& gl, const Material& material);

    // The layered slab's table (optics/LayeredTransportTable.h), remade when the optics change.
    // Without `wait`, the last tables stay while new ones are walked in the background.
    const optics::LayeredTransportTable& updateLayeredTable(QOpenGLFunctions_4_5_Core& gl, const Material& material, bool wait);

    unsigned layered_texture_ = 0;  // 2D array: reflected in enamel, reflected via dentine, transmitted
    unsigned ball_texture_ = 0;     // the ball's nine (LayeredTransportTable::ball), by enamel thickness and radius
    // The environment's mean radiance (E0 / pi, the ball's band 0), remade with the image.
    glm::vec3 meanRadiance(const Environment& environment);
    const EnvironmentImage* mean_radiance_of_ = nullptr;
    glm::vec3 mean_radiance_{0.f};
    std::unique_ptr<optics::LayeredTransportTable> layered_table_;
    LayerOptics layered_enamel_, layered_dentine_;
    bool layered_saliva_ = false;
    double layered_saliva_eta_ = 0.0;
    unsigned transport_texture_ = 0;
    LayerOptics transport_enamel_;
    EnamelScattering transport_model_ = EnamelScattering::KubelkaMunk;
    unsigned profile_texture_ = 0;
    unsigned roles_texture_ = 0;  // each surface's role (SurfaceRole) by tooth index
    std::vector<std::uint8_t> roles_;
    LayerOptics profile_dentine_;
    double profile_enamel_eta_ = 0.0;
    double profile_radius_mm_ = 0.0;
};

class ToothShadingPassPlugin final : public QObject, public RenderPassPlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID OPAL_RENDER_PASS_IID FILE "plugin.json")
    Q_INTERFACES(opal::RenderPassPlugin)

private:
    std::unique_ptr<RenderPass> doCreatePass() const override { return std::make_unique<ToothShadingPass>(); }
};

}  // namespace opal::passes
