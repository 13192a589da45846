#pragma once
// Plugin kind "render-pass": makes one kind of RenderPass. The host asks for a pass on the GL
// thread, once per renderer (a window and a headless renderer each get their own). The settings
// it lists are set by the user (opal-render --set NAME=VALUE) and read by its pass from
// FrameContext::scene().effects.

#include "opal/plugin/PluginInterface.h"
#include "opal/render/RenderPass.h"
#include "opal/scene/EffectSettings.h"

#include <QtPlugin>

#include <memory>
#include <vector>

namespace opal {

class RenderPassPlugin : public PluginInterface {
public:
    std::unique_ptr<RenderPass> createPass() const { return doCreatePass(); }
    std::vector<EffectParameter> parameters() const { return doParameters(); }

private:
    virtual std::unique_ptr<RenderPass> doCreatePass() const = 0;
    virtual std::vector<EffectParameter> doParameters() const { return {}; }
};

}  // namespace opal

#define OPAL_RENDER_PASS_IID "org.opal.RenderPass/1"
Q_DECLARE_INTERFACE(opal::RenderPassPlugin, OPAL_RENDER_PASS_IID)
