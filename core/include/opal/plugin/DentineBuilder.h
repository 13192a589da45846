#pragma once
// Plugin kind "dentine-builder": makes the inner (dentine) surface of a tooth from its enamel
// surface. It runs whenever the geometry changes, off the UI thread; it must be reentrant.

#include "opal/mesh/ToothMesh.h"
#include "opal/plugin/PluginInterface.h"
#include "opal/scene/Tooth.h"

#include <QtPlugin>

#include <string>

namespace opal {

// A builder that returns a mesh with the enamel's vertex count promises that vertex i of the
// dentine is the image of vertex i of the enamel; any other vertex count means a surface of
// its own, mapped to the enamel by nearest point.
class DentineBuilder : public PluginInterface {
public:
    // The method's short name, as given to --dentine: "scaling", "robust".
    std::string method() const { return doMethod(); }
    Result<ToothMesh> build(const Tooth& tooth, const EnamelThickness& thickness) const;

private:
    virtual std::string doMethod() const = 0;
    virtual Result<ToothMesh> doBuild(const Tooth& tooth, const EnamelThickness& thickness) const = 0;
};

}  // namespace opal

#define OPAL_DENTINE_BUILDER_IID "org.opal.DentineBuilder/1"
Q_DECLARE_INTERFACE(opal::DentineBuilder, OPAL_DENTINE_BUILDER_IID)
