#pragma once
// The robust dentine: the enamel surface offset inward, vertex for vertex, by the enamel
// thickness t(v) of eq. 5, limited where the tooth is too thin for it and repaired where the
// offset folds. Unlike the paper's scaling towards the barycentre it follows the tooth's own
// shape, so deep fissures, lingual hollows and merged arches keep their dentine inside.
//
// 1. Directions: the inward normals seen at the scale of t (SmoothedNormals.h), so that
//    neighbours' offsets do not cross over one another where the scan is noisy.
// 2. Room: a ray along each direction, cast against the enamel closed by caps over its holes
//    (a crown shell is closed at its margin), finds the distance h to the opposite wall.
// 3. Offsets o = min(t, κ·h), κ = 0.4: where the tooth is thicker than 2.5 t the dentine lies at
//    t; where it is thinner it thins out with it (its own thickness is (1 - 2κ) h), which gives
//    the paper's all-enamel edges (§2.4). The thinned offsets are smoothed under that limit.
// 4. Onto the offset surface: each point moves on until it lies at o from the enamel (under a
//    fissure, in a furcation or across a convex edge, o along the direction is nearer than o):
//    along its direction where that leads away from the enamel, else straight away from it.
// 5. Untangling: triangles that folded over a cusp or ridge sharper than t are smoothed with
//    their surroundings, until the folds stop shrinking.
// 6. Repair (CGAL, exact predicates): where the offset still crosses itself or the enamel, the
//    region is smoothed and, after a few rounds, its displacements shrunk, until no crossing is
//    left or the crossings stop getting fewer; the dentine with the fewest is kept, and what
//    still crosses then goes, as a last resort, just under the enamel (all enamel there).
// 7. Where the scan has no inside (it crosses itself, or folds flat onto itself) the faces still
//    crossing are left out (NoInside.h).
// Vertices of a margin (boundary) move in the margin's plane, perpendicular to the height axis,
// so that the dentine's margin stays aligned with the enamel's, where that plane leads into the
// tooth (not along a ragged gum cut that runs over the lingual floor).

#include "opal/mesh/ToothMesh.h"
#include "opal/scene/Tooth.h"
#include "opal/util/Result.h"

#include <memory>
#include <vector>

namespace opal {
class MeshAdjacency;
class PatchedTriangleBvh;
}

namespace opal::dentine {

struct RobustOffsetReport {
    int repair_rounds = 0;             // rounds of self-intersection repair that were needed
    std::size_t repaired_vertices = 0;  // vertices whose offset the repair shrank
    std::size_t thinned_vertices = 0;   // vertices with o < t (too little room for t)
    // A scan that crosses itself: its own crossing pairs, and those its dentine keeps where
    // the repair could not separate them.
    std::size_t scan_crossings = 0;
    std::size_t inherited_crossings = 0;
    // Dentine faces left crossing the enamel: where its holes do not cap into a closed surface
    // (an open sheet), or where the repair stopped before it separated them.
    std::size_t enamel_crossings = 0;
    bool enamel_closable = true;  // its holes cap into a closed surface: it has an inside
    std::size_t recomputed_vertices = 0;  // all of them, or those an edit reached
    // Vertices the repair's last resort put just under the enamel, around crossings it could not
    // undo otherwise.
    std::size_t collapsed_vertices = 0;
    // Faces left out of the dentine where the scan bounds no solid (within 2 t of where it crosses
    // itself or folds flat onto itself) and they still crossed (NoInside.h). The dentine keeps
    // every vertex, index for index, but then not every face of the enamel.
    std::size_t left_out_faces = 0;
    // Of a scan that crosses itself, the dentine points found outside the solid it bounds (where
    // its surface is turned inside out), whose faces are left out too.
    std::size_t outside_the_solid = 0;
    // Wall-clock time of each step, in ms (steps 1-6 of the list above; setup: the tooth's frame
    // and eq. 5 at each vertex; reach: what an edit reaches; trees: the hierarchies over the
    // enamel's triangles).
    struct StepTimes {
        double setup = 0, reach = 0, directions = 0, trees = 0, room = 0, offsets = 0, onto_offset = 0, untangle = 0,
               repair = 0;
    } ms;
};

struct RobustOffsetOptions {
    double room_fraction = 0.4;     // κ
    double direction_scale = 1.0;   // of the directions' smoothing, in mean enamel thicknesses
    int smoothing_rounds = 4;       // of the thinned offsets
    int distance_steps = 3;         // Newton steps onto the offset surface
    double closest_tolerance = 0.02;  // of those steps' closest enamel points, a fraction of their distance
    int untangle_rounds = 16;       // smoothing of folded triangles (the most)
    double fold_cosine = -0.5;      // neighbouring triangles folded back further than this are folded
    int smoothing_only_repairs = 4;  // repair rounds that smooth before any also shrinks
    int scan_crossings_round = 4;     // repair rounds after which the scan's own crossings are sought
    int stalled_repairs = 6;          // rounds without fewer crossings after which the repair stops
    int max_repair_rounds = 40;
};

// What a build found at each vertex, kept for the next edit of the tooth: the points farther
// than t from the edit, and nearer ones whose direction it turns by less than 0.02 rad, keep
// their directions, rooms and offsets (an edit changes them there by less than the smoothing of
// the directions does), and the enamel's hierarchy is patched.
struct OffsetState {
    std::vector<glm::dvec3> inward;
    std::vector<double> room, offset;
    // The hierarchy over the enamel's triangles, patched with the faces the next edit moves
    // instead of built anew.
    std::shared_ptr<const PatchedTriangleBvh> enamel_tree;
    // The enamel's neighbourhoods, which an edit (it moves vertices only) leaves as they were.
    std::shared_ptr<const MeshAdjacency> adjacency;
    // Per enamel face, where the scan has no inside: the faces left out of the dentine (those the
    // edit does not reach stay out), and those around the scan's own crossings. Empty if none.
    std::vector<char> left_out, no_inside_zone;
};

// An edit that moved some of the enamel's vertices (the mesh is otherwise the same): the
// dentine is recomputed where the edit can reach (about 2.5 t around the moved vertices, where
// they are and where they were) and kept from `previous_dentine` elsewhere; farther than t from
// the edit, from where it was and, with `previous_state`, along its directions. With
// `previous_state`, of the points within reach only those the edit changed are recomputed: the
// points it moved, those whose direction turned or whose room changed, and those that a moved
// face came near (or left); the others keep their point exactly.
struct LocalEdit {
    const ToothMesh& previous_enamel;
    const ToothMesh& previous_dentine;
    std::vector<int> moved;  // vertex indices
    const OffsetState* previous_state = nullptr;
};

// Fails if the repair cannot remove every self-intersection of the offset away from the scan's
// own crossings and folds; the faces still crossing near those are left out instead (step 7).
// `state`, if given, receives what this build found at each vertex, for the next edit.
Result<ToothMesh> offsetDentine(const ToothMesh& enamel, const glm::dvec3& height_axis, const EnamelThickness& thickness,
                                const RobustOffsetOptions& options = {}, RobustOffsetReport* report = nullptr,
                                const LocalEdit* edit = nullptr, OffsetState* state = nullptr);

}  // namespace opal::dentine
