#include "ToothShadingPass.h"

#include "opal/optics/EnamelTransport.h"
#include "opal/optics/LayeredTransportTable.h"
#include "opal/optics/PlainSurface.h"
#include "opal/optics/ScatteringKernel.h"

#include <QOpenGLFunctions_4_5_Core>

#include <array>
#include <cmath>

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
                                {"enamel.front.position", "enamel.front.normal", "enamel.map", "enamel.back.normal", "thickness",
                                 "enamel.front.chord", "enamel.front.transport.enamel", "enamel.front.transport.dentine",
                                 "enamel.front.transport.far"},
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
    gl.glBindTextureUnit(12, frame.texture("enamel.front.chord"));
    gl.glBindTextureUnit(13, frame.texture("enamel.front.transport.enamel"));
    gl.glBindTextureUnit(14, frame.texture("enamel.front.transport.dentine"));
    gl.glBindTextureUnit(15, frame.texture("enamel.front.transport.far"));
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
    const bool layered = m.enamel_scattering == EnamelScattering::LayeredTransport;
    gl.glUniform1i(uniform("layeredTransport"), layered);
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
    float kernel_radius = static_cast<float>(kernel.radius_mm);
    if (layered) {
        // The layered slab's own exit profile spreads the irradiance; the table gives the rest.
        const optics::LayeredTransportTable& table = updateLayeredTable(gl, m, frame.settings().wait_for_material_tables);
        offsets = table.tap_offset_mm;
        weights = table.tap_weight;
        kernel_radius = static_cast<float>(table.kernel_radius_mm);
        gl.glBindTextureUnit(10, layered_texture_);
        gl.glBindTextureUnit(11, ball_texture_);
        const glm::vec3 mean = meanRadiance(frame.scene().environment);
        gl.glUniform3fv(uniform("environmentMeanRadiance"), 1, &mean.x);
        gl.glUniform3f(uniform("ballRadii"), static_cast<float>(optics::LayeredTransportTable::min_radius_mm),
                       static_cast<float>(optics::LayeredTransportTable::max_radius_mm),
                       static_cast<float>(optics::LayeredTransportTable::radius_samples));
        gl.glUniform2f(uniform("layeredMinThickness"), static_cast<float>(optics::LayeredTransportTable::min_enamel_mm), 0.f);
        gl.glUniform2f(uniform("layeredMaxThickness"), static_cast<float>(optics::LayeredTransportTable::max_enamel_mm),
                       static_cast<float>(optics::LayeredTransportTable::max_dentine_mm));
        gl.glUniform2f(uniform("layeredSamples"), static_cast<float>(optics::LayeredTransportTable::enamel_samples),
                       static_cast<float>(optics::LayeredTransportTable::dentine_samples));
        gl.glUniform1f(uniform("layeredDiffuseTransmittance"), static_cast<float>(table.diffuse_front_transmittance));
        gl.glUniform3f(uniform("frontFaceMoments"), float(table.front_face_moments[0]), float(table.front_face_moments[1]),
                       float(table.front_face_moments[2]));
        gl.glUniform1f(uniform("exitCosine"), float(table.exit_cosine));
    } else {
        for (int i = 0; i < 12; ++i) {
            offsets[i] = glm::vec2(kernel.taps[i].offset_mm);
            weights[i] = glm::vec3(kernel.taps[i].weight);
        }
    }
    gl.glUniform2fv(uniform("tapOffset"), 12, &offsets[0].x);
    gl.glUniform3fv(uniform("tapWeight"), 12, &weights[0].x);
    gl.glUniform1f(uniform("kernelRadius"), kernel_radius);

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

glm::vec3 ToothShadingPass::meanRadiance(const Environment& environment) {
    if (environment.image.get() == mean_radiance_of_) return mean_radiance_;
    // Over the sphere: each row weighted by its solid angle, sin(theta).
    glm::dvec3 sum(0.0);
    double weight = 0.0;
    if (const EnvironmentImage* image = environment.image.get()) {
        for (int y = 0; y < image->height; ++y) {
            const double w = std::sin((y + 0.5) / image->height * 3.14159265358979323846);
            for (int x = 0; x < image->width; ++x) {
                const float* rgb = &image->rgb[(static_cast<std::size_t>(y) * image->width + x) * 3];
                sum += w * glm::dvec3(rgb[0], rgb[1], rgb[2]);
                weight += w;
            }
        }
    }
    mean_radiance_ = weight > 0.0 ? glm::vec3(sum / weight) : glm::vec3(0.f);
    mean_radiance_of_ = environment.image.get();
    return mean_radiance_;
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

const optics::LayeredTransportTable& ToothShadingPass::updateLayeredTable(QOpenGLFunctions_4_5_Core& gl, const Material& material,
                                                                         bool wait) {
    const bool same = layered_texture_ && layered_table_ && material.enamel == layered_enamel_ &&
                      material.dentine == layered_dentine_ && material.saliva == layered_saliva_ &&
                      material.saliva_eta == layered_saliva_eta_;
    if (same) return *layered_table_;
    if (!wait && layered_table_) {
        // Keep drawing with the last tables until the walk of the new ones is done.
        auto ready = optics::layeredTransportTableIfReady(material);
        if (!ready) return *layered_table_;
        layered_table_ = std::make_unique<optics::LayeredTransportTable>(std::move(*ready));
    } else {
        layered_table_ = std::make_unique<optics::LayeredTransportTable>(optics::layeredTransportTableFor(material));
    }
    using Table = optics::LayeredTransportTable;
    auto upload = [&](unsigned& texture, int height, const std::vector<const std::vector<glm::vec3>*>& layers) {
        const auto count = static_cast<int>(layers.size());
        if (!texture) {
            gl.glCreateTextures(GL_TEXTURE_2D_ARRAY, 1, &texture);
            gl.glTextureStorage3D(texture, 1, GL_RGBA32F, Table::enamel_samples, height, count);  // four channels: llvmpipe filters RGB32F slowly
            gl.glTextureParameteri(texture, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
            gl.glTextureParameteri(texture, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
            gl.glTextureParameteri(texture, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
            gl.glTextureParameteri(texture, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        }
        for (int layer = 0; layer < count; ++layer)
            gl.glTextureSubImage3D(texture, 0, 0, 0, layer, Table::enamel_samples, height, 1, GL_RGB, GL_FLOAT, layers[layer]->data());
    };
    upload(layered_texture_, Table::dentine_samples,
           {&layered_table_->reflected_enamel, &layered_table_->reflected_dentine, &layered_table_->transmitted});
    std::vector<const std::vector<glm::vec3>*> ball_layers;
    for (const auto& part : layered_table_->ball) ball_layers.push_back(&part);
    upload(ball_texture_, Table::radius_samples, ball_layers);
    layered_enamel_ = material.enamel;
    layered_dentine_ = material.dentine;
    layered_saliva_ = material.saliva;
    layered_saliva_eta_ = material.saliva_eta;
    return *layered_table_;
}

void ToothShadingPass::releaseResources(QOpenGLFunctions_4_5_Core& gl) {
    if (layered_texture_) gl.glDeleteTextures(1, &layered_texture_);
    layered_texture_ = 0;
    if (ball_texture_) gl.glDeleteTextures(1, &ball_texture_);
    ball_texture_ = 0;
    layered_table_.reset();
    if (roles_texture_) gl.glDeleteTextures(1, &roles_texture_);
    roles_texture_ = 0;
    roles_.clear();
    if (transport_texture_) gl.glDeleteTextures(1, &transport_texture_);
    transport_texture_ = 0;
    if (profile_texture_) gl.glDeleteTextures(1, &profile_texture_);
    profile_texture_ = 0;
}

}  // namespace opal::passes
