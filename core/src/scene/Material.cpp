#include "opal/scene/Material.h"

#include "opal/optics/ToothOptics.h"

namespace opal {

namespace {
LayerOptics fromTable(const optics::LayerMeasurements& table) {
    LayerOptics layer;
    layer.eta = table.eta;
    layer.sigma_a = glm::dvec3(table.sigma_a_per_mm.value);
    const double red = table.sigma_s_632nm_per_mm.value, green = table.sigma_s_543nm_per_mm.value;
    layer.sigma_s = {red, green, optics::extrapolateToBlue(red, green)};
    layer.g = table.g.value;
    return layer;
}
}  // namespace

const char* enamelScatteringName(EnamelScattering model) {
    switch (model) {
    case EnamelScattering::Paper: return "paper";
    case EnamelScattering::KubelkaMunk: return "kubelka-munk";
    case EnamelScattering::LayeredTransport: return "transport";
    }
    return "transport";
}

Material Material::paperDefaults() {
    Material m;
    m.enamel = fromTable(optics::enamelTable1());
    m.dentine = fromTable(optics::dentineTable1());
    m.saliva_eta = optics::saliva_eta;
    return m;
}

}  // namespace opal
