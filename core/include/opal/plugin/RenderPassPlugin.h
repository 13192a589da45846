#pragma once
// Plugin kind "render-pass": makes one kind of RenderPass. The host asks for a pass on the GL
// thread, once per renderer (a window and a headless renderer each get their own).

#include "opal/plugin/PluginInterface.h"
#include "opal/render/RenderPass.h"

#include <QtPlugin>

#include <memory>

namespace opal {

class RenderPassPlugin : public PluginInterface {
public:
    std::unique_ptr<RenderPass> createPass() const { return doCreatePass(); }

private:
    virtual std::unique_ptr<RenderPass> doCreatePass() const = 0;
};

}  // namespace opal

#define OPAL_RENDER_PASS_IID "org.opal.RenderPass/1"
Q_DECLARE_INTERFACE(opal::RenderPassPlugin, OPAL_RENDER_PASS_IID)
