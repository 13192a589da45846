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

#include "opal/mesh/TriangleBvh.h"
#include "opal/mesh/VertexClustering.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <memory>
#include <vector>

namespace opal::layers {

// The hierarchy the chords are cast against: the triangles of a closed surface (its holes capped,
// wound outwards).
std::shared_ptr<const TriangleBvh> chordSurface(const IndexedTriangles& closed);

// For the vertices `which` of `positions` (each with its normal): the chord along -normal to
// `surface` (mm), at most `longest_mm` (a ray that leaves through a hole, or whose normal is zero,
// gets `longest_mm`), written into `chords` (as long as `positions`). Each ray starts `start_mm`
// (per vertex; none: a tenth of a micrometre) inside, past what it should not meet: the triangles
// round its own vertex, or the surface it was measured on where the vertex has moved out of it.
// Both cores.
void castInwardChords(const TriangleBvh& surface, const std::vector<glm::vec3>& positions,
                      const std::vector<glm::vec3>& normals, const std::vector<std::uint32_t>& which, float longest_mm,
                      std::vector<float>& chords, const std::vector<float>* start_mm = nullptr);

// Every vertex's: for the first `normals.size()` vertices of `closed`.
std::vector<float> inwardChords(const IndexedTriangles& closed, const std::vector<glm::vec3>& normals, float longest_mm);

// One surface's chords kept from one version of it to the next, so that an edit casts again
// only the rays of the vertices it moved (a brush dab moves a few hundred), against the surface
// as last measured whole: until a quarter of the vertices have moved since, then, and for a
// surface of another vertex count, every ray against the surface as it is. (What an edit changes
// on the far side of its own rays, and the moved part of the surface as the others' rays see it,
// waits for that: a difference of the edit's displacement, tenths of a millimetre.) Holds the
// hierarchy, about 100 bytes a triangle.
class InwardChordCache {
public:
    explicit InwardChordCache(float longest_mm) : longest_mm_(longest_mm) {}
    // `closed`: the surface with its holes capped; its first positions.size() vertices are the
    // vertices measured.
    const std::vector<float>& update(const IndexedTriangles& closed, std::vector<glm::vec3> positions, std::vector<glm::vec3> normals);
    // How many rays the last update cast.
    std::size_t lastCast() const { return last_cast_; }
    // The vertices and their chords as last updated.
    const std::vector<glm::vec3>& positions() const { return positions_; }
    const std::vector<float>& chords() const { return chords_; }

private:
    float longest_mm_;
    std::shared_ptr<const TriangleBvh> surface_;
    std::vector<glm::vec3> positions_, normals_;
    std::vector<glm::vec3> whole_positions_;  // where the vertices were when the surface was measured
    std::vector<float> chords_;
    std::size_t moved_since_whole_ = 0, last_cast_ = 0;
};

}  // namespace opal::layers
