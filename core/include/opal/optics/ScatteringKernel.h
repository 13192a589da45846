#pragma once
// The 12-tap kernel of Hable et al. (the paper's [5]) with its weights derived from the dipole
// for the current dentine coefficients rather than fitted to skin.
//
// Each tap stands for an annulus of the plane around the shaded point. The annuli's edges split
// the reflectance of the widest channel into twelve equal parts out to the radius that holds 99%
// of it, so that taps sit where the light comes from; each tap lies at the radius that halves its
// annulus's reflectance, at a golden-angle turn from the previous one. A tap's weight is the exact
// reflectance of its annulus, per channel, so the weights sum to the captured part of the total
// diffuse reflectance Rd.

#include "opal/optics/Dipole.h"
#include "opal/scene/Material.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <vector>

namespace opal::optics {

struct KernelTap {
    glm::dvec2 offset_mm;  // in the tangent plane
    glm::dvec3 weight;     // per channel
};

struct ScatteringKernel {
    std::array<KernelTap, 12> taps;
    double radius_mm = 0.0;    // outer edge of the last annulus
    glm::dvec3 total_rd{0.0};  // the dipole's total diffuse reflectance per channel
};

ScatteringKernel buildScatteringKernel(const std::array<Dipole, 3>& channels);

// The radial profile as a table for the GPU (the paper's "precomputed diffuse reflectance
// texture"): Rd(r) per channel at `samples` radii spaced evenly from 0 to radius_mm.
std::vector<glm::vec3> diffuseReflectanceTable(const std::array<Dipole, 3>& channels, double radius_mm, int samples);

// The three dipoles of a layer (R, G, B) with its index relative to the layer outside it.
std::array<Dipole, 3> dipolesFor(const LayerOptics& layer, double eta_outside);

}  // namespace opal::optics
