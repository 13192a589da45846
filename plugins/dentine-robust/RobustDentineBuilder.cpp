#include "RobustDentineBuilder.h"

#include "RobustOffset.h"

#include <QtGlobal>

namespace opal::dentine {

Result<ToothMesh> RobustDentineBuilder::doBuild(const Tooth& tooth, const EnamelThickness& thickness) const {
    RobustOffsetReport report;
    auto dentine = offsetDentine(tooth.enamel(), tooth.heightAxis(), thickness, {}, &report);
    if (dentine && report.scan_crossings > 0)
        qWarning("%s: the scan intersects itself in %zu places; its dentine keeps %zu crossings",
                 tooth.name().c_str(), report.scan_crossings, report.inherited_crossings);
    if (dentine && report.enamel_crossings > 0)
        qWarning("%s: %zu dentine faces cross the enamel (%s)", tooth.name().c_str(), report.enamel_crossings,
                 report.enamel_closable ? "where the scan crosses itself, the repair could not separate them"
                                        : "an open sheet, whose holes do not close: it has no inside");
    return dentine;
}

}  // namespace opal::dentine
