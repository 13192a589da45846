#pragma once
// The Henyey-Greenstein phase function that the paper uses for p(theta_s) in eqs. 2-4:
// p(theta) = (1 - g^2) / (4 pi (1 + g^2 - 2 g cos theta)^(3/2)), per steradian.

namespace opal::optics {

double henyeyGreenstein(double cos_theta, double g);

// Samples cos(theta) with density p(theta) * 2 pi (over cos theta), from a uniform u in [0,1).
double sampleHenyeyGreensteinCosine(double g, double u);

}  // namespace opal::optics
