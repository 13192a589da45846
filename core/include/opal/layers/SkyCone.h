#pragma once
// What of the environment a point of the tooth's surface sees: the cone of directions round it
// that leave the tooth without meeting it again, as an axis (the mean of those directions, the
// "bent normal") and an openness (their share of the hemisphere over the point).
//
// The enamel mirrors what lies along its reflected direction. On a convex crown that is the
// environment; between two roots, in a fissure or in the hollow of an incisor's lingual face it
// is the tooth itself, a half or less as bright as a white sky, and the mirrored sky there shone
// as a streak of light the path tracer does not show. The shading takes the environment within
// the cone and the tooth's own light outside it (tooth_shading.frag).
//
// A cone of the same solid angle as the open directions, round their mean, is how screen-space
// and baked occlusion stand in for a visibility function (Jimenez et al. 2016, "Practical
// real-time strategies for accurate indirect occlusion"): one vec4 a vertex, where the function
// itself would want nine or more coefficients.

#include "opal/mesh/TriangleBvh.h"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <vector>

namespace opal::layers {

// axis: unit (the normal where every direction is open or none is); openness: in [0, 1].
struct SkyCone {
    glm::vec3 axis{0.f, 0.f, 1.f};
    float openness = 1.f;
    glm::vec4 packed() const { return {axis, openness}; }
};

// The cone of each point (on `surface`, a closed surface wound outwards, with its unit normal),
// from `rays` directions spread evenly over its hemisphere (a spiral of equal solid angles, turned
// about the normal by an angle of the point's own, so that neighbours' rays do not line up). A ray
// meets the surface if it hits a triangle beyond a micrometre. Both cores.
std::vector<SkyCone> skyCones(const TriangleBvh& surface, const std::vector<glm::vec3>& positions,
                              const std::vector<glm::vec3>& normals, int rays = 96);

}  // namespace opal::layers
