#pragma once
// The Henyey-Greenstein phase function that the paper uses for p(theta_s) in eqs. 2-4:
// p(theta) = (1 - g^2) / (4 pi (1 + g^2 - 2 g cos theta)^(3/2)), per steradian.

namespace opal::optics {

double henyeyGreenstein(double cos_theta, double g);

// The share of scattered light that goes forward (into the hemisphere around the incident
// direction): integral over cos theta in [0,1] of 2 pi p. For g = 0.96 it is 0.991.
double henyeyGreensteinForwardFraction(double g);

// Samples cos(theta) with density p(theta) * 2 pi (over cos theta), from a uniform u in [0,1).
double sampleHenyeyGreensteinCosine(double g, double u);

}  // namespace opal::optics
