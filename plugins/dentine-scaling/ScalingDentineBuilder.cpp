#include "ScalingDentineBuilder.h"

#include "opal/layers/DentineScaling.h"

namespace opal::dentine {

Result<ToothMesh> ScalingDentineBuilder::doBuild(const Tooth& tooth, const EnamelThickness& thickness) const {
    const layers::ToothFrame frame = layers::toothFrame(tooth.enamel(), tooth.heightAxis());
    return layers::scaleToDentine(tooth.enamel(), frame, thickness);
}

}  // namespace opal::dentine
