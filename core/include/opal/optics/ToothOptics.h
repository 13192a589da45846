#pragma once
// Table 1 of the paper as data: the measured optical properties of enamel and dentine at three
// wavelengths, each with its interval, and the mapping of those wavelengths onto Opal's R, G, B.
//
// R is the 632 nm column and G the 543 nm column. No column lies in the blue, so B (460 nm)
// continues the power law sigma_s ~ lambda^-b through the red and green values: b = 3.69 for
// enamel (close to Rayleigh's 4, as expected of its sub-micron crystallites); dentine's sigma_s
// is equal at 632 and 543 nm and stays flat. sigma_a has one value for all wavelengths. The
// 1053 nm column is kept for reference and for checks; it is not rendered.

#include "opal/scene/Material.h"

#include <string>
#include <vector>

namespace opal::optics {

struct Measured {
    double value = 0.0;
    double low = 0.0;   // the measured interval
    double high = 0.0;
    bool contains(double v) const { return v >= low && v <= high; }
};

struct LayerMeasurements {
    std::string layer;          // "enamel", "dentine"
    double eta = 1.0;
    Measured sigma_a_per_mm;    // all wavelengths
    Measured sigma_s_1053nm_per_mm, sigma_s_632nm_per_mm, sigma_s_543nm_per_mm;
    Measured g;
};

const LayerMeasurements& enamelTable1();
const LayerMeasurements& dentineTable1();
inline constexpr double saliva_eta = 1.33;
inline constexpr double rendered_wavelengths_nm[3] = {632.0, 543.0, 460.0};

// The blue channel's sigma_s from the red (632 nm) and green (543 nm) ones.
double extrapolateToBlue(double sigma_s_red, double sigma_s_green);

// A parameter set outside a measured interval is allowed (Opal renders it) and reported here:
// one line per parameter, "enamel.sigma_s (G, 543 nm) = 20 mm^-1 is outside the measured
// 7.5 .. 13.5 mm^-1 (Table 1)". The B channel is checked against the extrapolation of the
// interval's ends.
std::vector<std::string> outsideMeasuredIntervals(const Material& material);

}  // namespace opal::optics
