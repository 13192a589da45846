#pragma once

#include "RecentDentines.h"

#include "opal/plugin/DentineBuilder.h"

#include <QObject>

namespace opal::dentine {

// Opal's default dentine: the enamel offset inward on CGAL (RobustOffset.h does the work). A
// tooth that comes back edited (some vertices moved) is updated where the edit reaches.
class RobustDentineBuilder final : public QObject, public DentineBuilder {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID OPAL_DENTINE_BUILDER_IID FILE "plugin.json")
    Q_INTERFACES(opal::DentineBuilder)

private:
    std::string doMethod() const override { return "robust"; }
    Result<ToothMesh> doBuild(const Tooth& tooth, const EnamelThickness& thickness) const override;

    mutable RecentDentines recent_;
};

}  // namespace opal::dentine
