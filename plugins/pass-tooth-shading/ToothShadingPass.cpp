#include "ToothShadingPass.h"

#include "opal/optics/EnamelTransport.h"
#include "opal/optics/PlainSurface.h"
#include "opal/optics/ScatteringKernel.h"

#include <QOpenGLFunctions_4_5_Core>

#include <array>

namespace opal::passes {

namespace {
// Paths through the enamel up to this length are tabulated; beyond it (grazing views through
// thick enamel) the last value is used, where the transport is below 1e-3 in every channel.
constexpr double max_transport_path_mm = 32.0;
constexpr int transport_samples = 512;

// A 1D RGB table as a linearly filtered texture, made on first use and refilled after.
void uploadTable(QOpenGLFunctions_4_5_Core& gl, unsigned& texture, const std::vector<glm::vec3>& table) {
    const auto samples = static_cast<GLsizei>(table.size());
    if (!texture) {
        gl.glCreateTextures(GL_TEXTURE_1D, 1, &texture);
        gl.glTextureStorage1D(texture, 1, GL_RGB32F, samples);
        gl.glTextureParameteri(texture, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        gl.glTextureParameteri(texture, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        gl.glTextureParameteri(texture, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    }
    gl.glTextureSubImage1D(texture, 0, 0, samples, GL_RGB, GL_FLOAT, table.data());
}

const char* const aov_names[] = {"aov.saliva_reflection", "aov.enamel_reflection", "aov.enamel_single",
                                 "aov.enamel_multiple",  "aov.dentine_multiple",  "aov.backlit",
                                 "aov.dentine_single"};
}  // namespace

PassDeclaration ToothShadingPass::doDeclare() const {
    PassDeclaration declaration{"tooth-shading",
                                {"enamel.front.position", "enamel.front.normal", "enamel.map", "enamel.back.normal", "thickness"},
                                {{"radiance", TextureFormat::RGBA16F}}};
    for (const char* aov : aov_names) declaration.writes.push_back({aov, TextureFormat::RGBA16F});
    return declaration;
}

void ToothShadingPass::doExecute(FrameContext& frame) {
    auto& gl = frame.gl();
    frame.bindTargets(
        {"radiance", aov_names[0], aov_names[1], aov_names[2], aov_names[3], aov_names[4], aov_names[5], aov_names[6]});
    const unsigned program = this->program();
    gl.glUseProgram(program);
    gl.glBindTextureUnit(0, frame.texture("enamel.front.position"));
    gl.glBindTextureUnit(1, frame.texture("enamel.front.normal"));
    gl.glBindTextureUnit(2, frame.texture("enamel.map"));
    gl.glBindTextureUnit(3, frame.texture("thickness"));
    gl.glBindTextureUnit(5, frame.texture("enamel.back.normal"));
    frame.bindEnvironment(program);

    auto uniform = [&](const char* name) { return gl.glGetUniformLocation(program, name); };
    auto vec3 = [&](const char* name, const glm::dvec3& v) {
        const glm::vec3 f(v);
        gl.glUniform3fv(uniform(name), 1, &f.x);
    };
    const glm::mat4 view_projection = frame.projection() * frame.view();
    gl.glUniformMatrix4fv(uniform("viewProjection"), 1, GL_FALSE, &view_projection[0][0]);
    gl.glUniform3fv(uniform("eye"), 1, &frame.eye().x);
    gl.glUniform2f(uniform("frameSize"), static_cast<float>(frame.width()), static_cast<float>(frame.height()));

    const Material& m = frame.scene().material;
    vec3("enamelSigmaA", m.enamel.sigma_a);
    vec3("enamelSigmaS", m.enamel.sigma_s);
    gl.glUniform1f(uniform("enamelG"), static_cast<float>(m.enamel.g));
    gl.glUniform1f(uniform("enamelEta"), static_cast<float>(m.enamel.eta));
    gl.glUniform1i(uniform("saliva"), m.saliva);
    gl.glUniform1f(uniform("salivaEta"), static_cast<float>(m.saliva_eta));
    gl.glUniform1f(uniform("pT"), static_cast<float>(m.p_t));
    gl.glUniform1f(uniform("roughnessExponent"), static_cast<float>(m.fresnel_roughness_exponent));
    gl.glUniform1i(uniform("enamelMultipleScattering"), m.enamel_scattering == EnamelScattering::KubelkaMunk);
    gl.glUniform1ui(uniform("terms"), frame.settings().shading_terms);

    vec3("dentineSigmaA", m.dentine.sigma_a);
    vec3("dentineSigmaS", m.dentine.sigma_s);
    gl.glUniform1f(uniform("dentineG"), static_cast<float>(m.dentine.g));
    gl.glUniform1f(uniform("dentineEta"), static_cast<float>(m.dentine.eta));
    const optics::ScatteringKernel kernel = optics::buildScatteringKernel(optics::dipolesFor(m.dentine, m.enamel.eta));
    updateProfile(gl, m, 2.0 * kernel.radius_mm);
    gl.glBindTextureUnit(4, profile_texture_);
    updateTransportTable(gl, m);
    gl.glBindTextureUnit(6, transport_texture_);
    gl.glUniform1f(uniform("transportMaxPath"), static_cast<float>(max_transport_path_mm));
    gl.glUniform1f(uniform("profileRadius"), static_cast<float>(profile_radius_mm_));
    std::array<glm::vec2, 12> offsets;
    std::array<glm::vec3, 12> weights;
    for (int i = 0; i < 12; ++i) {
        offsets[i] = glm::vec2(kernel.taps[i].offset_mm);
        weights[i] = glm::vec3(kernel.taps[i].weight);
    }
    gl.glUniform2fv(uniform("tapOffset"), 12, &offsets[0].x);
    gl.glUniform3fv(uniform("tapWeight"), 12, &weights[0].x);
    gl.glUniform1f(uniform("kernelRadius"), static_cast<float>(kernel.radius_mm));

    updateRoles(gl, frame.scene());
    gl.glBindTextureUnit(7, roles_texture_);
    std::array<glm::vec3, 2> albedo;
    std::array<float, 2> eta, gloss;
    for (int k = 0; k < 2; ++k) {
        const optics::PlainSurface plain = optics::plainSurfaceOf(k == 0 ? SurfaceRole::Gingiva : SurfaceRole::CastBase);
        albedo[k] = glm::vec3(plain.albedo);
        eta[k] = static_cast<float>(plain.eta);
        gloss[k] = static_cast<float>(plain.gloss);
    }
    gl.glUniform3fv(uniform("plainAlbedo"), 2, &albedo[0].x);
    gl.glUniform1fv(uniform("plainEta"), 2, eta.data());
    gl.glUniform1fv(uniform("plainGloss"), 2, gloss.data());
    frame.drawFullscreenTriangle();
}

void ToothShadingPass::updateRoles(QOpenGLFunctions_4_5_Core& gl, const Scene& scene) {
    std::vector<std::uint8_t> roles;
    for (const Tooth& tooth : scene.teeth) roles.push_back(static_cast<std::uint8_t>(tooth.role()));
    if (roles.empty()) roles.push_back(static_cast<std::uint8_t>(SurfaceRole::Tooth));
    if (roles_texture_ && roles == roles_) return;
    if (roles_texture_ && roles.size() != roles_.size()) {
        gl.glDeleteTextures(1, &roles_texture_);
        roles_texture_ = 0;
    }
    if (!roles_texture_) {
        gl.glCreateTextures(GL_TEXTURE_1D, 1, &roles_texture_);
        gl.glTextureStorage1D(roles_texture_, 1, GL_R8UI, static_cast<GLsizei>(roles.size()));
        // An integer texture with the default linear filter is incomplete and reads as 0.
        gl.glTextureParameteri(roles_texture_, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        gl.glTextureParameteri(roles_texture_, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }
    gl.glTextureSubImage1D(roles_texture_, 0, 0, static_cast<GLsizei>(roles.size()), GL_RED_INTEGER, GL_UNSIGNED_BYTE, roles.data());
    roles_ = std::move(roles);
}

void ToothShadingPass::updateProfile(QOpenGLFunctions_4_5_Core& gl, const Material& material, double radius_mm) {
    const LayerOptics& d = material.dentine;
    const bool same = profile_texture_ && d.sigma_a == profile_dentine_.sigma_a && d.sigma_s == profile_dentine_.sigma_s &&
                      d.g == profile_dentine_.g && d.eta == profile_dentine_.eta &&
                      material.enamel.eta == profile_enamel_eta_ && radius_mm == profile_radius_mm_;
    if (same) return;
    constexpr int samples = 256;
    uploadTable(gl, profile_texture_,
                optics::diffuseReflectanceTable(optics::dipolesFor(d, material.enamel.eta), radius_mm, samples));
    profile_dentine_ = d;
    profile_enamel_eta_ = material.enamel.eta;
    profile_radius_mm_ = radius_mm;
}

void ToothShadingPass::updateTransportTable(QOpenGLFunctions_4_5_Core& gl, const Material& material) {
    const LayerOptics& e = material.enamel;
    const bool same = transport_texture_ && e.sigma_a == transport_enamel_.sigma_a && e.sigma_s == transport_enamel_.sigma_s &&
                      e.g == transport_enamel_.g && material.enamel_scattering == transport_model_;
    if (same) return;
    uploadTable(gl, transport_texture_,
                optics::enamelTransportTable(e, material.enamel_scattering, max_transport_path_mm, transport_samples));
    transport_enamel_ = e;
    transport_model_ = material.enamel_scattering;
}

void ToothShadingPass::releaseResources(QOpenGLFunctions_4_5_Core& gl) {
    if (roles_texture_) gl.glDeleteTextures(1, &roles_texture_);
    roles_texture_ = 0;
    roles_.clear();
    if (transport_texture_) gl.glDeleteTextures(1, &transport_texture_);
    transport_texture_ = 0;
    if (profile_texture_) gl.glDeleteTextures(1, &profile_texture_);
    profile_texture_ = 0;
}

}  // namespace opal::passes
