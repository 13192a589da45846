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
    // The dentine of `tooth` (whose enamel's connectivity is `connectivity`): the one built lately
    // if the tooth has not changed since, updated where an edit reaches, or built anew;
    // `kept_state` receives what the build found at each vertex, for the next edit.
    Result<ToothMesh> dentineOf(const Tooth& tooth, const EnamelThickness& thickness, std::uint64_t connectivity,
                                RobustOffsetReport& report, std::shared_ptr<const OffsetState>& kept_state) const;

    mutable RecentDentines recent_;
};

}  // namespace opal::dentine
