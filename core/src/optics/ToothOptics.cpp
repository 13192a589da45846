#include "opal/optics/ToothOptics.h"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace opal::optics {

namespace {
constexpr double per_cm = 0.1;  // 1 cm^-1 = 0.1 mm^-1
Measured plusMinus(double value_per_cm, double spread_per_cm) {
    return {value_per_cm * per_cm, (value_per_cm - spread_per_cm) * per_cm, (value_per_cm + spread_per_cm) * per_cm};
}
}  // namespace

const LayerMeasurements& enamelTable1() {
    // sigma_a "< 1 cm^-1": we take 0.5 within [0, 1].
    static const LayerMeasurements enamel{"enamel", 1.63, {0.05, 0.0, 0.1}, plusMinus(15, 5), plusMinus(60, 18),
                                          plusMinus(105, 30), {0.96, 0.94, 0.98}};
    return enamel;
}

const LayerMeasurements& dentineTable1() {
    static const LayerMeasurements dentine{"dentine", 1.49, plusMinus(3.5, 0.5), plusMinus(260, 78), plusMinus(280, 84),
                                           plusMinus(280, 84), {0.93, 0.91, 0.95}};
    return dentine;
}

double extrapolateToBlue(double sigma_s_red, double sigma_s_green) {
    const double red_nm = rendered_wavelengths_nm[0], green_nm = rendered_wavelengths_nm[1],
                 blue_nm = rendered_wavelengths_nm[2];
    if (!(sigma_s_red > 0.0) || !(sigma_s_green > 0.0)) return sigma_s_green;
    const double b = std::log(sigma_s_green / sigma_s_red) / std::log(red_nm / green_nm);
    return sigma_s_green * std::pow(green_nm / blue_nm, b);
}

namespace {
std::string number(double v) {
    std::ostringstream out;
    out << std::setprecision(4) << v;
    return out.str();
}

void check(std::vector<std::string>& report, const std::string& name, double value, double low, double high,
           const char* unit) {
    if (value >= low - 1e-12 && value <= high + 1e-12) return;
    report.push_back(name + " = " + number(value) + unit + " is outside the measured " + number(low) + " .. " +
                     number(high) + unit + " (Table 1)");
}

void checkLayer(std::vector<std::string>& report, const LayerOptics& layer, const LayerMeasurements& table) {
    const std::string& name = table.layer;
    const char* per_mm = " mm^-1";
    const char* channels[3] = {"R, 632 nm", "G, 543 nm", "B, 460 nm"};
    for (int c = 0; c < 3; ++c)
        check(report, name + ".sigma_a (" + channels[c] + ")", layer.sigma_a[c], table.sigma_a_per_mm.low,
              table.sigma_a_per_mm.high, per_mm);
    check(report, name + ".sigma_s (" + std::string(channels[0]) + ")", layer.sigma_s[0], table.sigma_s_632nm_per_mm.low,
          table.sigma_s_632nm_per_mm.high, per_mm);
    check(report, name + ".sigma_s (" + std::string(channels[1]) + ")", layer.sigma_s[1], table.sigma_s_543nm_per_mm.low,
          table.sigma_s_543nm_per_mm.high, per_mm);
    const double blue_low = extrapolateToBlue(table.sigma_s_632nm_per_mm.low, table.sigma_s_543nm_per_mm.low);
    const double blue_high = extrapolateToBlue(table.sigma_s_632nm_per_mm.high, table.sigma_s_543nm_per_mm.high);
    check(report, name + ".sigma_s (" + std::string(channels[2]) + ", extrapolated)", layer.sigma_s[2],
          std::min(blue_low, blue_high), std::max(blue_low, blue_high), per_mm);
    check(report, name + ".g", layer.g, table.g.low, table.g.high, "");
}
}  // namespace

std::vector<std::string> outsideMeasuredIntervals(const Material& material) {
    std::vector<std::string> report;
    checkLayer(report, material.enamel, enamelTable1());
    checkLayer(report, material.dentine, dentineTable1());
    return report;
}

}  // namespace opal::optics
