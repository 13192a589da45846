#pragma once
// How far the tooth reaches behind each point of its surface: the length of the chord from a
// vertex straight inwards, along minus its normal, to where it leaves the closed surface again.
//
// The shading stands the tooth in, at each pixel, for a ball (optics/LayeredSlab.h,
// simulateBall). How much of the light that enters the far side of the ball comes through to the
// near side depends on how far away that far side is; the radius of curvature around the pixel
// says nothing about that: the cusp of a molar curves as tightly as its root, but behind the
// cusp lies the whole crown and behind the root its other side, a few millimetres away. The
// chord along the normal is the ball's diameter where the tooth is one, and measures the depth
// behind the point where it is not.

#include "opal/mesh/VertexClustering.h"

#include <glm/vec3.hpp>

#include <vector>

namespace opal::layers {

// For the first `normals.size()` vertices of `closed` (a closed surface, its holes capped,
// wound outwards): the chord along -normal (mm), at most `longest_mm` (a ray that leaves through
// a hole, or whose normal is zero, gets `longest_mm`).
std::vector<float> inwardChords(const IndexedTriangles& closed, const std::vector<glm::vec3>& normals, float longest_mm);

}  // namespace opal::layers
