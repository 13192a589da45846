#pragma once
// An example effect plugin: coffee, tea or tobacco stain on the teeth, as a render pass that
// modifies the tooth-shading pass's "radiance". The model is in StainOptics.h; the settings
// below are set with `opal-render --set stains.severity=0.9` and listed by --list-plugins.

#include <opal/plugin/RenderPassPlugin.h>
#include <opal/render/ShaderPass.h>

#include <QObject>

namespace opal::stains {

// The settings, with the defaults of a moderate coffee or tea stain.
const EffectParameter& severityParameter();
const EffectParameter& opticalDepthParameter();
const EffectParameter& marginParameter();
const EffectParameter& cervicalBandParameter();
const EffectParameter& overallParameter();
const EffectParameter& patchinessParameter();
const EffectParameter& patchSizeParameter();

class StainPass final : public ShaderPass {
public:
    StainPass();

private:
    PassDeclaration doDeclare() const override;
    void doExecute(FrameContext& frame) override;
};

class StainPlugin : public QObject, public RenderPassPlugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID OPAL_RENDER_PASS_IID FILE "plugin.json")
    Q_INTERFACES(opal::RenderPassPlugin)

private:
    std::unique_ptr<RenderPass> doCreatePass() const override { return std::make_unique<StainPass>(); }
    std::vector<EffectParameter> doParameters() const override;
};

}  // namespace opal::stains
