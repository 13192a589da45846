#include "RobustOffset.h"

#include "EditReach.h"
#include "EnamelQueries.h"
#include "MeshIntersections.h"
#include "NoInside.h"
#include "SmoothedNormals.h"

#include "opal/layers/EnamelThickness.h"
#include "opal/mesh/BoundaryLoops.h"
#include "opal/mesh/MeshAdjacency.h"
#include "opal/mesh/MeshGeometry.h"
#include "opal/mesh/PatchedTriangleBvh.h"
#include "opal/mesh/TriangleBvh.h"
#include "opal/mesh/VertexFans.h"
#include "opal/util/ParallelFor.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <future>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace opal::dentine {

namespace {
using VertexHandle = ToothMesh::VertexHandle;
using FaceHandle = ToothMesh::FaceHandle;

// Milliseconds since it was made or last asked.
class Stopwatch {
public:
    double lap() {
        const auto now = std::chrono::steady_clock::now();
        const double ms = std::chrono::duration<double, std::milli>(now - last_).count();
        last_ = now;
        return ms;
    }

private:
    std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

OpenMesh::Vec3f toVec3f(const glm::dvec3& p) { return {float(p.x), float(p.y), float(p.z)}; }

// The direction of `d` within the margin's plane (perpendicular to the height axis), where
// there is one.
glm::dvec3 inMarginPlane(const glm::dvec3& d, const glm::dvec3& axis) {
    const glm::dvec3 flat = d - glm::dot(d, axis) * axis;
    const double length = glm::length(flat);
    return length > 1e-6 ? flat / length : d;
}

// Moves each vertex of `region` towards the centroid of its neighbours, `passes` times. A margin
// vertex follows its margin neighbours only and keeps its height along the axis, so that the
// margin stays in the cervical plane.
void smoothRegion(const MeshAdjacency& mesh, const std::vector<VertexHandle>& region, const std::vector<char>& margin,
                  const glm::dvec3& axis, int passes, std::vector<glm::dvec3>& position) {
    std::vector<glm::dvec3> smoothed(region.size());
    for (int pass = 0; pass < passes; ++pass) {
        // Each pass reads the positions before it (Jacobi), so its vertices are independent.
        parallelFor(region.size(), [&](std::size_t begin, std::size_t end) {
            for (std::size_t k = begin; k < end; ++k) {
                const int v = region[k].idx();
                glm::dvec3 sum(0.0);
                int count = 0;
                for (const int w : mesh.neighbours(v)) {
                    if (margin[std::size_t(v)] && !margin[std::size_t(w)]) continue;
                    sum += position[std::size_t(w)], ++count;
                }
                smoothed[k] = count ? sum / double(count) : position[std::size_t(v)];
                if (margin[std::size_t(v)]) smoothed[k] -= glm::dot(smoothed[k] - position[std::size_t(v)], axis) * axis;
            }
        }, 2048);
        for (std::size_t k = 0; k < region.size(); ++k) position[region[k].idx()] = smoothed[k];
    }
}

// Adds the neighbours of `region` to it, `rings` times. (Each ring after the first from the
// vertices the last one added: the neighbours of the others are in already.)
// How much finer a scan is than those the untangling and the repair were tuned on (the U3 crown
// shell, 48k triangles: enamel up to 15.7 median edges thick): 1 for them and any coarser one.
// The steps grow regions by rings and smooth by passes, which on the scan subdivided twice (16
// times the triangles) reach a quarter as far: it needed 30 rounds of repair, 20 s, where the
// scan itself needs 3.
double finenessOf(const ToothMesh& mesh, double t_high) {
    std::vector<double> lengths;
    lengths.reserve(mesh.n_edges());
    for (const auto e : mesh.edges()) lengths.push_back(mesh.calc_edge_length(e));
    if (lengths.empty()) return 1.0;
    std::nth_element(lengths.begin(), lengths.begin() + std::ptrdiff_t(lengths.size() / 2), lengths.end());
    const double median = lengths[lengths.size() / 2];
    constexpr double tuned_thickness_in_edges = 16.0;
    return median > 0.0 ? std::max(1.0, t_high / median / tuned_thickness_in_edges) : 1.0;
}

void growRegion(const MeshAdjacency& mesh, int rings, std::vector<char>& in_region, std::vector<VertexHandle>& region) {
    std::size_t from = 0;
    for (int ring = 0; ring < rings; ++ring) {
        const std::size_t size = region.size();
        for (std::size_t k = std::exchange(from, size); k < size; ++k)
            for (const int w : mesh.neighbours(region[k].idx()))
                if (!in_region[std::size_t(w)]) in_region[std::size_t(w)] = 1, region.emplace_back(w);
    }
}

// The faces with a corner in `region`, and the faces `also`, each once.
std::vector<FaceHandle> facesTouching(const ToothMesh& mesh, const std::vector<VertexHandle>& region,
                                      const std::vector<FaceHandle>& also) {
    std::vector<char> seen(mesh.n_faces(), 0);
    std::vector<FaceHandle> faces;
    auto add = [&](FaceHandle f) {
        if (!seen[f.idx()]) seen[f.idx()] = 1, faces.push_back(f);
    };
    for (const auto v : region)
        for (const auto f : mesh.vf_range(v)) add(f);
    for (const auto f : also) add(f);
    return faces;
}

// Drops the crossings between two faces `inherited` from the scan's own, and the faces through
// the enamel that are.
template <class Inherited>
void dropInherited(std::vector<FacePair>& crossings, std::vector<FaceHandle>& through, const Inherited& inherited) {
    crossings.erase(std::remove_if(crossings.begin(), crossings.end(),
                                   [&](const FacePair& pair) { return inherited(pair.first) && inherited(pair.second); }),
                    crossings.end());
    through.erase(std::remove_if(through.begin(), through.end(), inherited), through.end());
}

// The faces with a corner within `reach` of a corner of one of the `pairs`' faces, as a mask.
std::vector<char> facesNear(const ToothMesh& mesh, const std::vector<glm::dvec3>& point, const std::vector<FacePair>& pairs,
                            double reach) {
    std::vector<glm::dvec3> centres;
    for (const auto& [f, g] : pairs)
        for (const auto face : {f, g})
            for (const auto v : mesh.fv_range(face)) centres.push_back(point[v.idx()]);
    std::vector<char> near(mesh.n_vertices(), 0);
    parallelFor(mesh.n_vertices(), [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i)
            for (const glm::dvec3& c : centres)
                if (glm::dot(point[i] - c, point[i] - c) < reach * reach) {
                    near[i] = 1;
                    break;
                }
    });
    std::vector<char> faces(mesh.n_faces(), 0);
    for (const auto f : mesh.faces())
        for (const auto v : mesh.fv_range(f))
            if (near[v.idx()]) faces[f.idx()] = 1;
    return faces;
}

// One build of the dentine, in the steps of RobustOffset.h. The state the steps share is the
// enamel's, per vertex: its point, whether it is on a margin, its t, and what the steps find
// (direction, room, offset, the dentine point itself).
class DentineOffset {
    static constexpr double kKeptDirectionCosine = 0.9998;  // cos 0.02
public:
    DentineOffset(const ToothMesh& enamel, const glm::dvec3& height_axis, const EnamelThickness& thickness,
                  const RobustOffsetOptions& options, RobustOffsetReport& out, const LocalEdit* edit)
        : enamel_(enamel), adjacency_owner_(adjacencyOf(enamel, edit)), adjacency_(*adjacency_owner_), options_(options), out_(out), edit_(edit),
          kept_(edit && edit->previous_state ? edit->previous_state : nullptr), n_(enamel.n_vertices()),
          target_(layers::enamelThickness(enamel, height_axis, thickness)),
          axis_(glm::normalize(height_axis)), enamel_point_(n_), margin_(n_, 0), active_(n_, 1), warm_(n_, 0),
          position_(n_), inward_(n_), room_(n_, std::numeric_limits<double>::infinity()), offset_(n_), clear_at_(n_),
          clear_by_(n_, -std::numeric_limits<double>::infinity()) {
        for (const auto v : enamel.vertices()) enamel_point_[v.idx()] = toGlm(enamel.point(v)), bounds_.extend(enamel_point_[v.idx()]);
        for (const auto v : enamel.vertices()) margin_[v.idx()] = enamel.is_boundary(v) && marginPlaneLeadsInward(v);
        t_low_ = *std::min_element(target_.begin(), target_.end());
        t_high_ = *std::max_element(target_.begin(), target_.end());
        fineness_ = finenessOf(enamel, t_high_);
    }

    // What this build found at each vertex, for the next edit.
    OffsetState state() const {
        return {inward_, room_, offset_, queries_ ? queries_->wholeEnamel() : nullptr, adjacency_owner_, left_out_, no_inside_zone_};
    }

    // (Each mesh is returned as a prvalue or by the name every return gives, never copied: the
    // meshes have no moves.)
    Result<ToothMesh> run(OffsetState* state) {
        Stopwatch clock;
        if (Status reach = findWhatTheEditReaches(); !reach) return makeError(reach.error());
        out_.ms.reach = clock.lap();
        findDirections();
        // With the last build's state: of the vertices the edit reaches, those whose dentine it
        // left as it was are kept.
        if (kept_) keepWhatTheEditLeftAlone();
        findChangedFaces();
        out_.ms.directions = clock.lap();
        buildEnamelQueries();
        out_.ms.trees = clock.lap();
        findRoom();
        out_.ms.room = clock.lap();
        findOffsets();
        out_.ms.offsets = clock.lap();
        moveOntoOffsetSurface();
        out_.ms.onto_offset = clock.lap();
        untangle();
        keepInsideCaps();
        out_.ms.untangle = clock.lap();
        return repair(clock, state);
    }

private:
    // The enamel's neighbourhoods: after an edit, the last build's (an edit moves vertices, and
    // the mesh is otherwise the same).
    static std::shared_ptr<const MeshAdjacency> adjacencyOf(const ToothMesh& enamel, const LocalEdit* edit) {
        if (edit && edit->previous_state && edit->previous_state->adjacency) return edit->previous_state->adjacency;
        return std::make_shared<const MeshAdjacency>(enamel);
    }

    // A boundary vertex keeps to the margin's plane (a crown shell's cervical line, which the
    // dentine's follows) only where that plane leads into the tooth under each face around it.
    // Where it does not (an intraoral scan's ragged gum cut, which runs over the lingual floor and
    // up the sides of the teeth) the plane's direction runs along or out of a face, and the
    // dentine face there crosses the enamel face at any offset, however small.
    bool marginPlaneLeadsInward(VertexHandle v) const {
        const glm::dvec3 own = -toGlm(enamel_.normal(v));
        const glm::dvec3 in_plane = inMarginPlane(own, axis_);
        for (const glm::dvec3& normal : inwardFaceNormals(v))
            if (glm::dot(in_plane, normal) < 0.5) return false;
        return true;
    }

    // The inward unit normal of each face around `v`.
    std::vector<glm::dvec3> inwardFaceNormals(VertexHandle v) const {
        std::vector<glm::dvec3> normals;
        for (const auto f : enamel_.vf_range(v)) {
            std::array<glm::dvec3, 3> p;
            int k = 0;
            for (const auto w : enamel_.fv_range(f)) p[k++] = enamel_point_[w.idx()];
            const glm::dvec3 normal = glm::cross(p[1] - p[0], p[2] - p[0]);
            if (const double length = glm::length(normal); length > 0.0) normals.push_back(-normal / length);
        }
        return normals;
    }

    // The direction from `v` that leads farthest into the least favourable of the faces around it
    // (for a margin vertex, within the margin's plane): among the faces' own normals, their mean
    // and the bisectors of each two of them. The vertex normal, a mean, can lead out of one face
    // where they spread over more than a hemisphere's side (a flap of a scan's cut edge), and a
    // point moved along it, however little, lies outside that face.
    glm::dvec3 intoEveryFace(VertexHandle v) const {
        const std::vector<glm::dvec3> normals = inwardFaceNormals(v);
        std::vector<glm::dvec3> candidates = normals;
        glm::dvec3 mean(0.0);
        for (std::size_t a = 0; a < normals.size(); ++a) {
            mean += normals[a];
            for (std::size_t b = a + 1; b < normals.size(); ++b) candidates.push_back(normals[a] + normals[b]);
        }
        candidates.push_back(mean);
        const bool in_plane = margin_[v.idx()];
        glm::dvec3 best = -glm::normalize(toGlm(enamel_.normal(v)));
        if (in_plane) best = inMarginPlane(best, axis_);
        double best_worst = -2.0;
        for (glm::dvec3 d : candidates) {
            if (in_plane) d = inMarginPlane(d, axis_);
            const double length = glm::length(d);
            if (!(length > 1e-9)) continue;
            d /= length;
            double worst = 2.0;
            for (const glm::dvec3& n : normals) worst = std::min(worst, glm::dot(d, n));
            if (worst > best_worst) best_worst = worst, best = d;
        }
        return best;
    }

    // After an edit: the vertices it can reach are recomputed (active), the others keep their
    // dentine; the enamel asked about is the part within reach of the active vertices' queries
    // (rays that matter end within 2.5 t, points lie within 3 t of their vertex).
    Status findWhatTheEditReaches() {
        if (edit_) {
            std::vector<glm::dvec3> seeds;
            Aabb box = bounds_;
            box.extend(boundingBox(edit_->previous_enamel));
            moved_by_edit_.assign(n_, 0);
            for (const int i : edit_->moved) {
                if (i < 0 || std::size_t(i) >= n_) return makeError("the edit moved a vertex the enamel does not have");
                moved_by_edit_[std::size_t(i)] = 1;
                seeds.push_back(enamel_point_[i]);
                seeds.push_back(toGlm(edit_->previous_enamel.point(VertexHandle(i))));
            }
            const EditReach recompute(seeds, 2.5 * t_high_, box.min, box.max);
            const EditReach ask(seeds, 6.0 * t_high_, box.min, box.max);
            // The repair may also move kept points a little beyond the recomputed ones (a crossing
            // at the border), but no farther than 3 t from the edit.
            const EditReach repairable(seeds, 3.0 * t_high_, box.min, box.max);
            may_repair_.assign(n_, 0);
            std::vector<char> asked(n_, 0);
            for (std::size_t i = 0; i < n_; ++i) {
                may_repair_[i] = repairable.reaches(enamel_point_[i]);
                active_[i] = recompute.reaches(enamel_point_[i]);
                warm_[i] = active_[i];
                asked[i] = ask.reaches(enamel_point_[i]);
                position_[i] = toGlm(edit_->previous_dentine.point(VertexHandle(int(i))));
            }
            // Those within t of a moved vertex, over the surface from it, start afresh.
            std::vector<int> source(n_, -1);
            std::vector<int> front;
            for (const int i : edit_->moved) source[i] = i, front.push_back(i);
            while (!front.empty()) {
                const int i = front.back();
                front.pop_back();
                warm_[i] = 0;
                for (const auto w : enamel_.vv_range(VertexHandle(i)))
                    if (source[w.idx()] < 0 && glm::length(enamel_point_[w.idx()] - enamel_point_[source[i]]) < t_high_)
                        source[w.idx()] = source[i], front.push_back(w.idx());
            }
            query_faces_ = facesWithACornerIn(asked);
        }
        return Status::success();
    }

    // The faces whose dentine is recomputed: all, or those with a corner the edit reaches.
    void findChangedFaces() {
        out_.recomputed_vertices = std::size_t(std::count(active_.begin(), active_.end(), 1));
        changed_faces_ = facesWithACornerIn(active_);
    }

    // The faces with a corner among the vertices `marked`, in face order.
    std::vector<FaceHandle> facesWithACornerIn(const std::vector<char>& marked) const {
        std::vector<FaceHandle> faces;
        for (std::size_t f = 0; f < adjacency_.faceCount(); ++f) {
            const std::array<int, 3>& c = adjacency_.corners(int(f));
            if (marked[std::size_t(c[0])] || marked[std::size_t(c[1])] || marked[std::size_t(c[2])]) faces.emplace_back(int(f));
        }
        return faces;
    }

    // With the last build's state, a vertex the edit did not move whose direction it left as it
    // was (beyond t of it over the surface, or turned by less than kKeptDirectionCosine) keeps its
    // dentine point exactly, unless the edit changed what that point was made of: its room (its
    // ray met a face the edit moved, where the face was or where it is: its room, offset and
    // point are found again), or the enamel near its point (a moved face within 1.1 o and an edge
    // of it, where its distance to the enamel may have changed: it moves on from where it was; the
    // faces of the points kept lie clear of the moved enamel). A point kept where it was is the one
    // the last build found, which re-untangling would otherwise draw away, edit after edit. On the
    // 48k-triangle U3 crown a stroke over 5% of it recomputes 2.6k of the 15k vertices within
    // 2.5 t of it.
    void keepWhatTheEditLeftAlone() {
        std::vector<VertexHandle> moved;
        bool margin_moved = false;
        for (const int i : edit_->moved) moved.emplace_back(i), margin_moved = margin_moved || enamel_.is_boundary(VertexHandle(i));
        // The moved faces where they are and where they were.
        std::vector<TriangleBvh::Triangle> triangles;
        double longest = 0.0;
        for (const auto f : facesTouching(enamel_, moved, {})) {
            TriangleBvh::Triangle now, before;
            int k = 0;
            for (const auto v : enamel_.fv_range(f)) now[k] = enamel_point_[v.idx()], before[k++] = toGlm(edit_->previous_enamel.point(v));
            for (const auto& t : {now, before}) {
                triangles.push_back(t);
                for (int a = 0; a < 3; ++a) longest = std::max(longest, glm::length(t[a] - t[(a + 1) % 3]));
            }
        }
        const TriangleBvh moved_faces(std::move(triangles));
        const double start = 1e-5 * bounds_.diagonal();
        std::vector<char> new_room(n_, 0), near_moved(n_, 0);
        parallelFor(n_, [&](std::size_t begin, std::size_t end) {
            for (std::size_t i = begin; i < end; ++i) {
                if (!active_[i] || !warm_[i]) continue;
                const glm::dvec3& d = kept_->inward[i];
                // (A cap moved with the margin: its rays are cast again, as the enamel's faces are
                // not the only walls they meet.)
                const double farthest = std::min(4.0 * target_[i], kept_->room[i]) * (1.0 + 1e-9) + start;
                new_room[i] = margin_moved || (glm::length(d) > 0.0 && moved_faces.firstHit(enamel_point_[i] + start * d, d, farthest));
                const double near = 1.1 * kept_->offset[i] + longest;
                near_moved[i] = moved_faces.closest(position_[i], near * near).triangle >= 0;
            }
        });
        for (std::size_t i = 0; i < n_; ++i) {
            if (!active_[i] || !warm_[i]) continue;
            if (new_room[i]) warm_[i] = 0;
            else if (!near_moved[i]) active_[i] = 0;
        }
    }

    // 1. The inward directions: the reversed normals at the scale of the enamel thickness
    // (SmoothedNormals.h says why); on a margin, in the margin's plane. The scale follows t
    // along the height axis: the normals are smoothed at the thinnest and at the thickest enamel
    // and blended between by each vertex's own t.
    void findDirections() {
        // After an edit, with the last build's directions: only the vertices near it are asked.
        std::vector<char> wanted = active_;
        if (kept_)
            for (std::size_t i = 0; i < n_; ++i) wanted[i] = active_[i] && !warm_[i];
        // The two scales side by side, one on each core, from the same samples of the faces.
        const FaceNormalSamples samples = faceNormalSamples(enamel_, adjacency_, query_faces_);
        std::future<std::vector<glm::dvec3>> high_future;
        if (t_high_ > 1.05 * t_low_)
            high_future = std::async(std::launch::async, [&] {
                return smoothedNormals(enamel_, samples, options_.direction_scale * t_high_, wanted);
            });
        const std::vector<glm::dvec3> smooth_low = smoothedNormals(enamel_, samples, options_.direction_scale * t_low_, wanted);
        const std::vector<glm::dvec3> smooth_high = high_future.valid() ? high_future.get() : smooth_low;
        for (const auto v : enamel_.vertices()) {
            const std::size_t i = v.idx();
            if (kept_ && !wanted[i]) {
                inward_[i] = kept_->inward[i];
                continue;
            }
            const double w = t_high_ > t_low_ ? (target_[i] - t_low_) / (t_high_ - t_low_) : 0.0;
            const glm::dvec3 blend = (1.0 - w) * smooth_low[i] + w * smooth_high[i];
            const glm::dvec3 smooth = glm::length(blend) > 0.0 ? glm::normalize(blend) : smooth_low[i];
            const glm::dvec3 own = -glm::normalize(toGlm(enamel_.normal(v)));
            glm::dvec3 d = -smooth;
            // Where the smoothed direction turned far from the vertex's own (a sharp edge, the
            // two sides of a thin wall) it would leave the tooth sideways: the vertex keeps its own.
            if (!(glm::dot(d, own) >= 0.5)) d = own;
            if (margin_[i]) d = inMarginPlane(d, axis_);
            const double length = glm::length(d);
            inward_[i] = length > 0.0 ? d / length : glm::dvec3(0.0);
            // After an edit, a vertex it did not move whose direction turned by less than a
            // fiftieth of a radian (its point would move by a fiftieth of o) keeps its direction,
            // and with it perhaps its point (keepWhatTheEditLeftAlone): most of those within t of
            // the edit, whose smoothed normals take in the moved faces' but hardly turn.
            if (kept_ && !moved_by_edit_[i] && glm::dot(inward_[i], kept_->inward[i]) >= kKeptDirectionCosine)
                inward_[i] = kept_->inward[i], warm_[i] = 1;
        }
    }

    // The questions asked of the enamel (EnamelQueries.h): over its triangles and over the caps
    // that close its holes (a crown shell is closed at its margin).
    void buildEnamelQueries() {
        EnamelQueries::Caps caps;
        const std::vector<BoundaryLoop> loops = boundaryLoops(enamel_);
        // The enamel has an inside when its caps close it: no margin vertex is on two loops or
        // twice on one (an intraoral scan's ragged gum line is not closable, nor is a sheet's
        // inside defined).
        std::vector<int> on_loops(n_, 0);
        for (const BoundaryLoop& loop : loops)
            for (const auto v : loop.vertices) closable_ = closable_ && ++on_loops[v.idx()] == 1;
        // (Where the scan's edge touched itself at one vertex, the import split it, one per fan
        // of faces (MeshCleanup.h): its copies lie on the loops at one point.)
        if (closable_) {
            std::vector<std::array<float, 3>> rim;
            for (const BoundaryLoop& loop : loops)
                for (const auto v : loop.vertices) {
                    const auto& p = enamel_.point(v);
                    rim.push_back({p[0], p[1], p[2]});
                }
            std::sort(rim.begin(), rim.end());
            closable_ = std::adjacent_find(rim.begin(), rim.end()) == rim.end();
        }
        out_.enamel_closable = closable_;
        for (const BoundaryLoop& loop : loops) {
            auto& cap = caps.emplace_back();
            for (const auto& t : capTriangles(enamel_, loop))
                cap.push_back({enamel_point_[loop.vertices[t[0]].idx()], enamel_point_[loop.vertices[t[1]].idx()],
                               enamel_point_[loop.vertices[t[2]].idx()]});
        }
        if (edit_ && kept_ && kept_->enamel_tree) {
            // After an edit, the last build's hierarchy patched with the faces around the vertices
            // the edit moved.
            std::vector<VertexHandle> moved;
            for (const int i : edit_->moved) moved.emplace_back(i);
            queries_ = std::make_unique<EnamelQueries>(enamel_, caps, *kept_->enamel_tree,
                                                       facesTouching(enamel_, moved, {}));
        } else {
            queries_ = std::make_unique<EnamelQueries>(enamel_, caps, query_faces_);
        }
    }

    // 2. The room along each direction, against the enamel closed by its caps.
    void findRoom() {
        // The ray starts a little inside, so that it does not hit the faces around its own vertex.
        const double start = 1e-5 * bounds_.diagonal();
        parallelFor(n_, [&](std::size_t begin, std::size_t end) {
            for (std::size_t i = begin; i < end; ++i) {
                if (kept_ && (!active_[i] || warm_[i])) {
                    room_[i] = kept_->room[i];
                    continue;
                }
                if (!active_[i] || glm::length(inward_[i]) == 0.0) continue;
                // Room beyond 4 t changes nothing (the offset is t, the reach 2 t): it is not sought.
                // A cap is no wall of enamel but the opening where the tooth went on (a crown's
                // margin, the border of a crown split from its neighbours): the dentine may run
                // on towards it as the enamel does, so it counts as the middle of the room, not as
                // its far wall; beyond 2 t it is as good as none, and where no enamel is met
                // within 4 t it is not sought farther (on the U3 crown, the caps' searches took a
                // third of the room's time).
                bool at_cap = false;
                const double t = target_[i];
                if (const auto hit = queries_->room(enamel_point_[i] + start * inward_[i], inward_[i], 4.0 * t, &at_cap, 2.0 * t - start))
                    room_[i] = (at_cap ? 2.0 : 1.0) * (*hit + start);
            }
        });
    }

    // 3. The offsets o = min(t, κ·room), the thinned ones smoothed under that limit.
    void findOffsets() {
        std::vector<double> limit(n_), smoothed(n_);
        // Vertices whose offset is kept: those the edit does not reach and, with the last build's
        // state, those far from it.
        auto kept = [&](std::size_t i) { return !active_[i] || (kept_ && warm_[i]); };
        for (std::size_t i = 0; i < n_; ++i) {
            // A vertex the edit does not reach keeps its offset, as far as its dentine lies.
            limit[i] = !kept(i) ? std::min(target_[i], options_.room_fraction * room_[i])
                       : kept_  ? kept_->offset[i]
                                : glm::length(position_[i] - enamel_point_[i]);
            offset_[i] = limit[i];
            if (!kept(i) && limit[i] < target_[i]) ++out_.thinned_vertices;
        }
        for (int round = 0; round < options_.smoothing_rounds; ++round) {
            for (const auto v : enamel_.vertices()) {
                // Where there is room for t the offset is t, already smooth (eq. 5 is linear);
                // only the thinned vertices, whose room follows the scan's noise, are smoothed.
                smoothed[v.idx()] = offset_[v.idx()];
                if (kept(v.idx()) || limit[v.idx()] >= target_[v.idx()]) continue;
                double sum = 0.0;
                int count = 0;
                for (const auto w : enamel_.vv_range(v)) sum += offset_[w.idx()], ++count;
                const double mean = count ? sum / count : offset_[v.idx()];
                smoothed[v.idx()] = std::min(limit[v.idx()], 0.5 * (offset_[v.idx()] + mean));
            }
            offset_.swap(smoothed);
        }
    }

    // How far point i may go from its vertex: twice its offset, and half the room.
    double reach(std::size_t i) const { return std::min(2.0 * offset_[i], 0.5 * room_[i]); }

    // Moves point i on from `p` until it lies at o from the enamel (Newton steps on the distance
    // to its closest enamel point).
    glm::dvec3 toOffset(std::size_t i, glm::dvec3 p) {
        // A point found at least 0.85 o from the enamel is at o (well within the ±25% that the
        // guarantees allow); it stays at o while it moves by less than the difference from 0.8 o
        // (the distance changes no faster than the point moves): the untangling's small moves
        // need no new query. The search that finds nothing within 0.85 o ends where that sphere
        // leaves the boxes of the enamel's triangles: it costs less the further the sphere stays
        // from the enamel around the vertex, and took 40% longer asked for 0.9 o.
        // Where it finds the enamel nearer, its closest point is sought to within 2% of its
        // distance (closest_tolerance): such a point mostly lies at the bottom of a fissure or a
        // furrow, with walls all round at nearly the same distance, and the exact search measured
        // some 80 triangles there (the U3 crown's move onto the offset surface took 19.5 ms exactly,
        // 13.7 to within 1%, 10.4 to within 2%, with the figures within 0.005 of t). The step
        // then lands within about 2% of o.
        constexpr double near_enough = 0.8, found_clear = 0.85;
        if (glm::length(p - clear_at_[i]) <= clear_by_[i] - near_enough * offset_[i]) return p;
        const double s_max = reach(i);
        for (int step = 0; step < options_.distance_steps; ++step) {
            // Nothing within 0.85 o: already at o (most points, at once).
            const std::optional<glm::dvec3> closest = queries_->closestWithin(p, found_clear * offset_[i], options_.closest_tolerance);
            if (!closest) {
                clear_at_[i] = p, clear_by_[i] = found_clear * offset_[i];
                break;
            }
            const glm::dvec3 to_point = p - *closest;
            const double distance = glm::length(to_point);
            if (distance <= 0.0) break;
            const glm::dvec3 away = to_point / distance;
            const double rate = glm::dot(inward_[i], away);
            const double depth = glm::dot(p - enamel_point_[i], inward_[i]);
            if (rate >= 0.5) {
                // Newton along the direction: it leads away from the enamel.
                p += (std::min(s_max, depth + (offset_[i] - distance) / rate) - depth) * inward_[i];
                continue;
            }
            // Else the closest point is off to the side (a side wall's point beside a convex
            // edge, which moving on would run along): straight away from it.
            p += (offset_[i] - distance) * away;
            if (glm::length(p - enamel_point_[i]) > s_max) p = enamel_point_[i] + s_max * glm::normalize(p - enamel_point_[i]);
        }
        return p;
    }

    void keepInReach(std::size_t i) {
        const glm::dvec3 moved = position_[i] - enamel_point_[i];
        const double length = glm::length(moved);
        if (length > reach(i)) position_[i] = enamel_point_[i] + (reach(i) / length) * moved;
    }

    void keepActive(std::vector<VertexHandle>& region) const {
        if (!edit_) return;
        region.erase(std::remove_if(region.begin(), region.end(), [&](VertexHandle v) { return !active_[v.idx()]; }),
                     region.end());
    }

    // 4. Onto the offset surface. A point moved by o along its direction is nearer than o to the
    // enamel wherever the surface is concave (a fissure's walls, the furcation) or across a
    // convex edge: it moves on until it lies at o, but no further than it may reach.
    void moveOntoOffsetSurface() {
        parallelFor(n_, [&](std::size_t begin, std::size_t end) {
            for (std::size_t i = begin; i < end; ++i) {
                if (!active_[i]) continue;
                // After an edit, a point farther than t from it starts from where it was, which is
                // where a new start would lead it (its enamel around it is as it was): one query
                // says so. Nearer ones start afresh.
                if (!warm_[i]) position_[i] = enamel_point_[i] + offset_[i] * inward_[i];
                if (!margin_[i] && offset_[i] > 0.0) position_[i] = toOffset(i, position_[i]);
            }
        });
    }

    // 5. Untangling. Where the directions still converge within the offset (a cusp or ridge
    // sharper than t), neighbouring points pass one another and their triangles fold over. The
    // points of each folded triangle and two rings around it are smoothed towards their
    // neighbours' centroid, which undoes a fold as it does a wrinkle; the offset surface of such
    // a ridge is a crease, and the smoothed points spread along it. No CGAL here. A triangle is
    // not judged against its enamel triangle: under a fissure the steep walls' triangles lie
    // flat, which is right.
    void untangle() {
        std::vector<glm::dvec3> face_normal(enamel_.n_faces());
        auto faceNormal = [&](int f) {
            const std::array<int, 3>& c = adjacency_.corners(f);
            const glm::dvec3 cross = glm::cross(position_[std::size_t(c[1])] - position_[std::size_t(c[0])],
                                                position_[std::size_t(c[2])] - position_[std::size_t(c[0])]);
            const double length = glm::length(cross);
            return length > 0.0 ? cross / length : glm::dvec3(0.0);
        };
        // Folded: facing against the smoothed directions of its corners, or folded back against
        // a neighbour across an edge (a flap that lies the right way round but doubles back).
        auto folded = [&](int f) {
            const glm::dvec3& normal = face_normal[std::size_t(f)];
            glm::dvec3 outward(0.0);
            for (const int v : adjacency_.corners(f)) outward -= inward_[std::size_t(v)];
            // (A triangle collapsed to a line or a point has no side to face; the crossings check
            // judges it.)
            if (glm::dot(normal, normal) > 0.0 && !(glm::dot(normal, outward) > 0.0)) return true;
            for (const int g : adjacency_.across(f))
                if (g >= 0 && glm::dot(normal, face_normal[std::size_t(g)]) < options_.fold_cosine) return true;
            return false;
        };
        // The normals and the folds are found once, then after each round again only where
        // its points moved: a face's fold depends on its own normal and its neighbours'.
        // (On both cores: the faces are gathered first, each once, then measured and judged.)
        std::vector<char> needs_normal(enamel_.n_faces(), 0);
        std::vector<int> measured;
        auto measure = [&](int f) {
            if (!needs_normal[std::size_t(f)]) needs_normal[std::size_t(f)] = 1, measured.push_back(f);
        };
        for (const auto f : changed_faces_) {
            measure(f.idx());
            for (const int g : adjacency_.across(f.idx()))
                if (g >= 0) measure(g);
        }
        parallelFor(measured.size(), [&](std::size_t begin, std::size_t end) {
            for (std::size_t k = begin; k < end; ++k) face_normal[std::size_t(measured[k])] = faceNormal(measured[k]);
        }, 2048);
        std::vector<char> verdict(changed_faces_.size());
        parallelFor(changed_faces_.size(), [&](std::size_t begin, std::size_t end) {
            for (std::size_t k = begin; k < end; ++k) verdict[k] = folded(changed_faces_[k].idx());
        }, 2048);
        // Per face: whether it is folded, as last judged; whether its points moved this round.
        std::vector<char> is_folded(enamel_.n_faces(), 0), moved(enamel_.n_faces(), 0);
        std::vector<int> folded_faces;
        for (std::size_t k = 0; k < changed_faces_.size(); ++k)
            if (verdict[k]) folded_faces.push_back(changed_faces_[k].idx()), is_folded[changed_faces_[k].idx()] = 1;
        // The faces a round can change (the zone): those with a corner in a region so far, whose
        // normals change, and the faces across their edges, whose verdicts may (a face's verdict
        // depends on its normal and its neighbours'), as the regions reach them. The rounds sweep
        // these rather than every face with a recomputed corner: the folds' regions cover under
        // half of a crown. A folded face has a corner in the region made from it, so the zone
        // holds every folded face.
        std::vector<char> judged_here(enamel_.n_faces(), 0), in_zone(enamel_.n_faces(), 0), reached(n_, 0);
        for (const auto f : changed_faces_) judged_here[f.idx()] = 1;
        // (The zone's faces in face order, as the sweeps read best: listed again from the flags
        // when it grew.)
        std::vector<int> zone;
        auto reachZone = [&](const std::vector<VertexHandle>& region) {
            bool grew = false;
            for (const auto v : region) {
                if (reached[v.idx()]) continue;
                reached[v.idx()] = 1;
                for (const int f : adjacency_.faces(v.idx())) {
                    grew = grew || !in_zone[std::size_t(f)];
                    in_zone[std::size_t(f)] = 1;
                    for (const int g : adjacency_.across(f))
                        if (g >= 0) grew = grew || !in_zone[std::size_t(g)], in_zone[std::size_t(g)] = 1;
                }
            }
            if (!grew) return;
            zone.clear();
            for (std::size_t f = 0; f < in_zone.size(); ++f)
                if (in_zone[f]) zone.push_back(int(f));
        };
        std::vector<char> in_region(n_, 0);
        // Folds that smoothing does not undo in a few rounds are left to the repair.
        std::size_t fewest_folded = std::numeric_limits<std::size_t>::max();
        for (int round = 0, stalled = 0; round < options_.untangle_rounds && stalled < 4; ++round) {
            std::vector<VertexHandle> region;
            for (const int f : folded_faces)
                for (const int v : adjacency_.corners(f))
                    if (!in_region[std::size_t(v)]) in_region[std::size_t(v)] = 1, region.emplace_back(v);
            keepActive(region);
            if (region.empty()) break;
            // Progress is 2% fewer than when it last progressed: a region that hovers about one
            // size is stuck.
            if (double(region.size()) < 0.98 * double(fewest_folded))
                fewest_folded = region.size(), stalled = 0;
            else
                ++stalled;
            growRegion(adjacency_, rings(2), in_region, region);
            keepActive(region);
            reachZone(region);
            smoothRegion(adjacency_, region, margin_, axis_, passes(4), position_);
            parallelFor(region.size(), [&](std::size_t begin, std::size_t end) {
                for (std::size_t k = begin; k < end; ++k) {
                    const std::size_t i = region[k].idx();
                    // Repeated smoothing of a region that stays folded would draw it ever further
                    // in: no point goes further from its vertex than it may reach.
                    keepInReach(i);
                    // Smoothing draws the points of a concave stretch (under a fissure) towards the
                    // enamel: they move on to the offset surface again.
                    if (!margin_[i] && offset_[i] > 0.0) position_[i] = toOffset(i, position_[i]);
                }
            });
            // The faces around the points that moved get new normals; they and their neighbours
            // are judged again, the others keep their verdicts (inactive ones, after an edit).
            // (Each a sweep over the zone on both cores: cheaper than gathering the few thousand
            // faces around the region one by one on one.)
            parallelFor(zone.size(), [&](std::size_t begin, std::size_t end) {
                for (std::size_t k = begin; k < end; ++k) {
                    const std::size_t f = std::size_t(zone[k]);
                    const std::array<int, 3>& c = adjacency_.corners(int(f));
                    moved[f] = in_region[std::size_t(c[0])] | in_region[std::size_t(c[1])] | in_region[std::size_t(c[2])];
                    if (moved[f]) face_normal[f] = faceNormal(int(f));
                }
            }, 8192);
            for (const auto v : region) in_region[v.idx()] = 0;
            parallelFor(zone.size(), [&](std::size_t begin, std::size_t end) {
                for (std::size_t k = begin; k < end; ++k) {
                    const std::size_t f = std::size_t(zone[k]);
                    if (!judged_here[f]) continue;
                    bool judged = moved[f];
                    for (const int g : adjacency_.across(int(f))) judged = judged || (g >= 0 && moved[std::size_t(g)]);
                    if (judged) is_folded[f] = folded(int(f));
                }
            }, 8192);
            folded_faces.clear();
            for (const int f : zone)
                if (is_folded[std::size_t(f)]) folded_faces.push_back(f);
        }
    }

    // After the moves onto the offset surface and the untangling, which follow the enamel and not
    // the caps, a point near a wavy margin can have passed under the cap that closes it (out of
    // the crown): it goes back along its way from the vertex to halfway to the cap.
    // Returns the vertices it moved.
    std::vector<VertexHandle> keepInsideCaps() {
        if (!closable_) return {};
        const double start = 1e-5 * bounds_.diagonal();
        std::vector<char> moved_back(n_, 0);
        parallelFor(n_, [&](std::size_t begin, std::size_t end) {
            for (std::size_t i = begin; i < end; ++i) {
                if (!active_[i] || margin_[i]) continue;
                const glm::dvec3 moved = position_[i] - enamel_point_[i];
                const double length = glm::length(moved);
                if (length <= start) continue;
                const glm::dvec3 from = enamel_point_[i] + (start / length) * moved;
                if (const auto crossing = queries_->capCrossing(from, position_[i])) {
                    const double to_cap = start + *crossing * (length - start);
                    position_[i] = enamel_point_[i] + (0.5 * to_cap / length) * moved;
                    moved_back[i] = 1;
                }
            }
        });
        std::vector<VertexHandle> vertices;
        for (std::size_t i = 0; i < n_; ++i)
            if (moved_back[i]) vertices.emplace_back(int(i));
        return vertices;
    }

    // The repair smooths regions without regard to the caps, and can draw points of a thin crown
    // under one again (out of the crown): they go back as after the untangling, kept only if that
    // makes no crossing with the dentine or the enamel.
    void keepInsideCapsAfterRepair(ToothMesh& dentine, const std::vector<FaceHandle>& all_faces) {
        const std::vector<glm::dvec3> before = position_;
        std::vector<VertexHandle> moved = keepInsideCaps();
        for (const auto v : moved) dentine.set_point(v, toVec3f(position_[v.idx()]));
        // Where moving back makes a crossing, the points of the crossing faces stay where they
        // were, and the faces around them are checked again.
        for (int round = 0; round < 4 && !moved.empty(); ++round) {
            const std::vector<FaceHandle> checked = facesTouching(dentine, moved, {});
            std::vector<FaceHandle> crossing = throughTheEnamel(dentine, checked);
            for (const auto& [f, g] : selfIntersectionsOf(dentine, checked, all_faces, &adjacency_)) crossing.push_back(f), crossing.push_back(g);
            if (crossing.empty()) return;
            std::vector<char> stays(n_, 0);
            for (const auto f : crossing)
                for (const auto v : dentine.fv_range(f)) stays[v.idx()] = 1;
            std::vector<VertexHandle> still_moved;
            for (const auto v : moved) {
                if (!stays[v.idx()]) {
                    still_moved.push_back(v);
                    continue;
                }
                position_[v.idx()] = before[v.idx()];
                dentine.set_point(v, toVec3f(position_[v.idx()]));
            }
            // The faces of the points that went back are as they were before: checked already.
            if (still_moved.size() == moved.size()) break;
            moved.swap(still_moved);
        }
        for (const auto v : moved) {
            position_[v.idx()] = before[v.idx()];
            dentine.set_point(v, toVec3f(position_[v.idx()]));
        }
    }

    // The faces among `faces` that may touch the enamel: all but those whose corners were all
    // found clear of it by more than any point of the face lies from its nearest corner (the
    // longest edge over √3), less how far they have moved since.
    std::vector<FaceHandle> mayTouchTheEnamel(const std::vector<FaceHandle>& faces) const {
        // The dentine's corners are stored in floats: a margin for their rounding.
        const double rounding = 1e-6 * bounds_.diagonal();
        std::vector<char> may_touch(faces.size(), 0);
        parallelFor(faces.size(), [&](std::size_t begin, std::size_t end) {
            for (std::size_t k = begin; k < end; ++k) {
                std::array<glm::dvec3, 3> p;
                double clearance = std::numeric_limits<double>::infinity();
                const std::array<int, 3>& corners = adjacency_.corners(faces[k].idx());
                for (std::size_t c = 0; c < 3; ++c) {
                    const std::size_t i = std::size_t(corners[c]);
                    p[c] = position_[i];
                    clearance = std::min(clearance, clear_by_[i] - glm::length(position_[i] - clear_at_[i]));
                }
                const double longest = std::max({glm::length(p[1] - p[0]), glm::length(p[2] - p[1]), glm::length(p[0] - p[2])});
                may_touch[k] = !(clearance > longest / std::sqrt(3.0) + rounding);
            }
        }, 8192);
        std::vector<FaceHandle> left;
        for (std::size_t k = 0; k < faces.size(); ++k)
            if (may_touch[k]) left.push_back(faces[k]);
        return left;
    }

    // The dentine mesh's points set to the points found (position_).
    void placeAll(ToothMesh& dentine) const {
        for (std::size_t i = 0; i < n_; ++i) dentine.set_point(VertexHandle(int(i)), toVec3f(position_[i]));
    }

    // The faces among `faces` through the enamel (on an open sheet too: it has no inside, but its
    // faces are still not to be crossed).
    std::vector<FaceHandle> throughTheEnamel(const ToothMesh& dentine, const std::vector<FaceHandle>& faces) const {
        return facesCrossing(dentine, mayTouchTheEnamel(faces), enamel_);
    }

    // The last resort of the repair: around the crossings it could not undo (with itself, or
    // through the enamel where a wall is thinner than its triangles) the dentine goes to a hair's
    // breadth under the enamel, along the direction that leads into every face around each vertex
    // (intoEveryFace), round after round while faces next to those still cross. It is all enamel there, as at the paper's thin edges (an offset
    // that small cannot cross itself where the enamel does not). Faces `inherited` from the scan's
    // own crossings are left alone. `crossings` and `through` are all the dentine's crossings
    // with itself and through the enamel, as the repair found them; `all`, the faces a crossing
    // can involve. Returns the crossings with itself left.
    template <class Inherited>
    std::size_t collapseWhereItCrosses(ToothMesh& dentine, const Inherited& inherited, std::vector<FacePair> crossings,
                                       std::vector<FaceHandle> through, const std::vector<FaceHandle>& all) {
        // Kept only if it leaves fewer crossings (with itself first): next to a crease a dentine
        // this near the enamel can cross it where the offset did not.
        const std::size_t self_before = crossings.size(), through_before = through.size();
        std::vector<FacePair> crossings_before = crossings;
        std::vector<FaceHandle> through_before_list = through;
        const std::vector<glm::dvec3> before = position_;
        std::vector<char> collapsed(n_, 0);
        for (int round = 0; round < 10 && (!crossings.empty() || !through.empty()); ++round) {
            std::vector<char> in_region(n_, 0);
            std::vector<VertexHandle> region;
            std::vector<FaceHandle> crossing_faces(through);
            for (const auto& [f, g] : crossings) crossing_faces.push_back(f), crossing_faces.push_back(g);
            for (const auto face : crossing_faces)
                for (const auto v : dentine.fv_range(face))
                    if (!in_region[v.idx()]) in_region[v.idx()] = 2, region.push_back(v);
            growRegion(adjacency_, 1, in_region, region);
            keepActive(region);
            // The ring grown around the crossing goes under the enamel once; a corner of a face
            // still crossing goes ten times nearer to it (next to a fold of the scan's cut edge,
            // whose faces nearly lie on one another), as far as a ten-thousandth of t.
            region.erase(std::remove_if(region.begin(), region.end(),
                                        [&](VertexHandle v) {
                                            const std::size_t i = v.idx();
                                            return collapsed[i] >= 3 || (collapsed[i] && in_region[i] != 2);
                                        }),
                         region.end());
            if (region.empty()) break;
            for (const auto v : region) {
                const std::size_t i = v.idx();
                const double depth = 0.01 * t_low_ * std::pow(0.1, collapsed[i]);
                position_[i] = enamel_point_[i] + depth * intoEveryFace(v);
                dentine.set_point(v, toVec3f(position_[i]));
                ++collapsed[i];
            }
            // Checked again: the faces that moved, and those that crossed.
            const std::vector<FaceHandle> checked = facesTouching(dentine, region, crossing_faces);
            crossings = selfIntersectionsOf(dentine, checked, all, &adjacency_);
            through = throughTheEnamel(dentine, checked);
            dropInherited(crossings, through, inherited);
        }
        if (crossings.size() > self_before || (crossings.size() == self_before && through.size() >= through_before)) {
            position_ = before;
            for (std::size_t i = 0; i < n_; ++i)
                if (collapsed[i]) dentine.set_point(VertexHandle(int(i)), toVec3f(position_[i]));
            left_crossings_ = std::move(crossings_before), left_through_ = std::move(through_before_list);
            return self_before;
        }
        left_crossings_ = crossings, left_through_ = through;
        out_.collapsed_vertices =
            static_cast<std::size_t>(std::count_if(collapsed.begin(), collapsed.end(), [](char depth) { return depth > 0; }));
        out_.enamel_crossings = through.size();
        return crossings.size();
    }

    // 6. Repair. Where the offset surface still crosses itself (sheets that meet from two sides
    // of a fissure, a scan that folds, which an offset copies) or the enamel, the region around
    // the crossing is smoothed, and after a few rounds its displacements are also shrunk. After
    // the first full check (CGAL, exact predicates) only the faces the last repair moved, and
    // those still crossing, are checked again, against all the others.
    // With `state`, what the build found at each vertex is given it, for the next edit.
    Result<ToothMesh> repair(Stopwatch& clock, OffsetState* state) {
        Result<ToothMesh> built(std::in_place, enamel_);
        ToothMesh& dentine = *built;
        placeAll(dentine);
        // After an edit, a recomputed point within a thousandth of t of where it was goes back
        // there exactly (the recomputation differs by the rounding of its grids and trees): a face
        // whose corners all did is the face checked when the dentine was built, and is checked
        // again only against the enamel, which the edit moved.
        std::vector<FaceHandle> moved_faces = changed_faces_;
        if (edit_) {
            std::vector<char> moved(n_, 0);
            for (std::size_t i = 0; i < n_; ++i) {
                if (!active_[i]) continue;
                const VertexHandle v{int(i)};
                const auto& before = edit_->previous_dentine.point(v);
                if (glm::length(position_[i] - toGlm(before)) < 1e-3 * target_[i]) {
                    position_[i] = toGlm(before);
                    dentine.set_point(v, before);
                } else {
                    moved[i] = 1;
                }
            }
            moved_faces.clear();
            for (const auto f : changed_faces_)
                for (const auto v : dentine.fv_range(f))
                    if (moved[v.idx()]) {
                        moved_faces.push_back(f);
                        break;
                    }
        }

        std::vector<char> repaired(n_, 0);
        const std::vector<char> recomputed_by_edit = active_;
        // The faces a crossing can involve: all, or after an edit those near it (a crossing needs a
        // recomputed face, and the dentine lies within 2 t of its enamel).
        std::vector<FaceHandle> all_faces = edit_ ? query_faces_ : std::vector<FaceHandle>(dentine.faces_begin(), dentine.faces_end());
        // First all of them (after an edit, the recomputed ones: the others kept a dentine that
        // was checked when it was built).
        std::vector<FaceHandle> checked = edit_ ? moved_faces : all_faces;
        std::vector<FaceHandle> checked_against_enamel = edit_ ? changed_faces_ : all_faces;
        bool checking_all = !edit_;
        int round = 0;
        // Where the scan crosses itself (a cast's broken base, a flap of scanner noise) its offset
        // crosses itself around the same places, which no repair of the offset can undo. When the
        // repair drags on, the scan's own crossings are found, and the dentine's crossings among the
        // faces around them are left alone (and left out at the end where they still cross).
        std::vector<char> scan_crossing_zone;
        auto inherited = [&](FaceHandle f) { return !scan_crossing_zone.empty() && scan_crossing_zone[f.idx()]; };
        // After an edit of a scan with no inside in places: the faces the last build left out stay
        // out where the edit does not reach (they are no part of the dentine checked here), and the
        // faces around the scan's own crossings are known from the start.
        std::vector<char> stays_out;
        if (edit_ && kept_ && !kept_->left_out.empty()) {
            std::vector<char> reached(enamel_.n_faces(), 0);
            for (const auto f : changed_faces_) reached[f.idx()] = 1;
            stays_out.assign(enamel_.n_faces(), 0);
            for (std::size_t f = 0; f < stays_out.size(); ++f) stays_out[f] = kept_->left_out[f] && !reached[f];
            all_faces.erase(std::remove_if(all_faces.begin(), all_faces.end(), [&](FaceHandle f) { return stays_out[f.idx()]; }),
                            all_faces.end());
        }
        // (After the same rounds as in a full build: the first ones separate many of the
        // crossings around the scan's own.)
        const std::vector<char> kept_zone = edit_ && kept_ ? kept_->no_inside_zone : std::vector<char>();
        struct Fewest {
            std::size_t total = std::numeric_limits<std::size_t>::max();
            std::vector<FacePair> crossings;
            std::vector<FaceHandle> through_enamel;
            int round = 0;
            std::vector<glm::dvec3> position;
        } best;
        bool tried_last_resort = false;
        for (;;) {
            // (The two checks one after the other, each on both cores: side by side, each of their
            // loops took threads of its own.)
            std::vector<FaceHandle> through_enamel = throughTheEnamel(dentine, checked_against_enamel);
            std::vector<FacePair> crossings =
                checking_all ? selfIntersections(dentine, checked) : selfIntersectionsOf(dentine, checked, all_faces, &adjacency_);
            bool zone_found_now = false;
            if (round == options_.scan_crossings_round && scan_crossing_zone.empty() && !crossings.empty()) {
                if (!kept_zone.empty()) {
                    scan_crossing_zone = kept_zone, zone_found_now = true;
                } else {
                    const std::vector<FacePair> own = selfIntersections(enamel_);
                    out_.scan_crossings = own.size();
                    if (!own.empty()) scan_crossing_zone = facesNear(enamel_, enamel_point_, own, 2.0 * t_high_), zone_found_now = true;
                }
            }
            if (!scan_crossing_zone.empty()) dropInherited(crossings, through_enamel, inherited);
            if (crossings.empty() && through_enamel.empty()) {
                left_crossings_.clear(), left_through_.clear();
                break;
            }
            // The checked faces hold every crossing left (those of the last round were checked
            // again), so these counts are the dentine's. Where the repair stalls it can also
            // make things worse (a region grown over a thin wall pushes more of it through), so
            // the dentine with the fewest crossings is kept aside.
            if (zone_found_now) best.total = std::numeric_limits<std::size_t>::max();
            if (crossings.size() + through_enamel.size() < best.total) {
                best = {crossings.size() + through_enamel.size(), crossings, through_enamel, round, position_};
            }
            const bool no_progress = round >= options_.scan_crossings_round && round - best.round >= options_.stalled_repairs;
            const bool stalled = no_progress && (best.crossings.empty() || !scan_crossing_zone.empty());
            // A dentine that still crosses itself where the scan does not would be a failure: when
            // its repair stalls, the last resort is tried on the best dentine once, and kept if it
            // leaves no crossing; else the repair goes on to its last round.
            // The last resort, on the dentine with the fewest crossings; the crossings with itself
            // it leaves.
            auto lastResortOnTheBest = [&] {
                position_ = best.position;
                placeAll(dentine);
                out_.enamel_crossings = best.through_enamel.size();
                return collapseWhereItCrosses(dentine, inherited, best.crossings, best.through_enamel, all_faces);
            };
            if (no_progress && !stalled && !tried_last_resort) {
                tried_last_resort = true;
                const std::vector<glm::dvec3> now = position_;
                const RobustOffsetReport before = out_;
                if (lastResortOnTheBest() == 0) break;
                position_ = now;
                placeAll(dentine);
                out_ = before;
            }
            if (round == options_.max_repair_rounds || stalled) {
                // A scan that crosses itself (a cast's broken base, a flap of scanner noise) gives
                // an offset that crosses itself around the same places, and the local repair cannot
                // always separate them. What still crosses there is left out after the loop (step
                // 7); on a scan that does not cross itself, a crossing left elsewhere is a failure.
                lastResortOnTheBest();
                break;
            }
            ++round;
            out_.repair_rounds = round;
            // After an edit, a crossing at the border of what it reaches can involve a face with
            // points it kept (a recomputed corner, the others kept): those points may move too.
            // (One ring only: the faces with a corner the edit recomputed, not those the freed
            // points touch.)
            if (edit_)
                for (const auto& [f, g] : crossings)
                    for (const auto face : {f, g}) {
                        bool recomputed = false;
                        for (const auto v : dentine.fv_range(face)) recomputed = recomputed || recomputed_by_edit[v.idx()];
                        if (recomputed)
                            for (const auto v : dentine.fv_range(face)) active_[v.idx()] |= may_repair_[v.idx()];
                    }
            // The region: the crossing faces' vertices and, growing with the rounds, their rings.
            std::vector<char> in_region(n_, 0);
            std::vector<VertexHandle> region;
            auto add = [&](VertexHandle v) {
                if (!in_region[v.idx()]) in_region[v.idx()] = 1, region.push_back(v);
            };
            for (const auto& [f, g] : crossings)
                for (const auto face : {f, g})
                    for (const auto v : dentine.fv_range(face)) add(v);
            // Through the enamel (a wall thinner than the room along the directions said): back
            // towards the enamel's own side at once.
            for (const auto face : through_enamel)
                for (const auto v : dentine.fv_range(face)) {
                    if (!active_[v.idx()]) continue;
                    add(v);
                    position_[v.idx()] = enamel_point_[v.idx()] + 0.7 * (position_[v.idx()] - enamel_point_[v.idx()]);
                }
            growRegion(adjacency_, rings(1 + round / 4), in_region, region);
            keepActive(region);
            if (round > options_.smoothing_only_repairs)
                for (const auto v : region) position_[v.idx()] = enamel_point_[v.idx()] + 0.8 * (position_[v.idx()] - enamel_point_[v.idx()]);
            smoothRegion(adjacency_, region, margin_, axis_, passes(3), position_);
            for (const auto v : region) dentine.set_point(v, toVec3f(position_[v.idx()]));
            for (const auto v : region) repaired[v.idx()] = 1;
            // Check again the faces that moved, and those that crossed (a crossing the region
            // could not move, after an edit, stays in sight).
            std::vector<FaceHandle> crossed = through_enamel;
            for (const auto& [f, g] : crossings) crossed.push_back(f), crossed.push_back(g);
            checked = facesTouching(dentine, region, crossed);
            checked_against_enamel = checked;
            checking_all = false;
        }
        if (left_crossings_.empty() && left_through_.empty()) keepInsideCapsAfterRepair(dentine, all_faces);
        // What is left: the crossings the last resort left (with itself, and through the enamel)
        // and, where the scan crosses itself, those among the faces around its crossings, which
        // the repair left alone.
        std::vector<FacePair> pairs_left = left_crossings_;
        std::vector<FaceHandle> through_left = left_through_;
        if (!scan_crossing_zone.empty()) {
            std::vector<FaceHandle> zone_faces;
            for (const auto f : all_faces)
                if (inherited(f)) zone_faces.push_back(f);
            const std::vector<FacePair> among_zone = selfIntersections(dentine, zone_faces);
            pairs_left.insert(pairs_left.end(), among_zone.begin(), among_zone.end());
            const std::vector<FaceHandle> zone_through = facesCrossing(dentine, zone_faces, enamel_);
            through_left.insert(through_left.end(), zone_through.begin(), zone_through.end());
        }
        out_.repaired_vertices = static_cast<std::size_t>(std::count(repaired.begin(), repaired.end(), 1));
        no_inside_zone_ = scan_crossing_zone.empty() ? kept_zone : scan_crossing_zone;
        if (!pairs_left.empty() || !through_left.empty() || !no_inside_zone_.empty() || !stays_out.empty()) {
            leaveOutWhereThereIsNoInside(dentine, scan_crossing_zone, !no_inside_zone_.empty(), pairs_left, through_left, stays_out);
            if (out_.inherited_crossings > 0 && scan_crossing_zone.empty()) {
                built = makeError("the dentine offset still intersects itself in " + std::to_string(out_.inherited_crossings) +
                                  " places after " + std::to_string(round) + " rounds of repair");
                out_.ms.repair = clock.lap();
                return built;
            }
        }
        recomputeNormals(dentine);
        if (state) *state = this->state();
        out_.ms.repair = clock.lap();
        return built;
    }

    // Faces left out can leave a vertex with two fans of faces that meet only there (a bowtie):
    // no edge joins them, so to any check of the exported dentine they are two faces that touch,
    // a crossing (the one pair an outside check found in a merged arch's dentine). A fan of a few
    // faces hanging by that vertex goes too (and so on, a few times); a larger one stays, so
    // that leaving out cannot run along a sheet's edge, where every vertex has a fan only.
    void keepOneFanAtEachVertex(std::vector<char>& leave_out) const {
        std::vector<VertexHandle> to_check;
        for (const auto f : enamel_.faces())
            if (leave_out[f.idx()])
                for (const auto v : enamel_.fv_range(f)) to_check.push_back(v);
        constexpr int hanging_fan_faces = 3;
        std::vector<FaceHandle> kept;
        std::vector<std::array<std::uint32_t, 3>> corners;
        std::vector<int> fan;
        for (int round = 0; round < 4 && !to_check.empty(); ++round) {
            std::vector<VertexHandle> next;
            for (const VertexHandle v : to_check) {
                kept.clear();
                for (const auto f : enamel_.vf_range(v))
                    if (!leave_out[f.idx()]) kept.push_back(f);
                if (kept.size() < 2) continue;
                corners.resize(kept.size());
                for (std::size_t i = 0; i < kept.size(); ++i) {
                    int k = 0;
                    for (const auto w : enamel_.fv_range(kept[i])) corners[i][std::size_t(k++)] = std::uint32_t(w.idx());
                }
                const int fans = vertexFans(std::uint32_t(v.idx()), corners, fan);
                if (fans < 2) continue;
                std::vector<int> size(std::size_t(fans), 0);
                for (const int f : fan) ++size[std::size_t(f)];
                const int largest = int(std::max_element(size.begin(), size.end()) - size.begin());
                for (std::size_t i = 0; i < kept.size(); ++i)
                    if (fan[i] != largest && size[std::size_t(fan[i])] <= hanging_fan_faces) {
                        leave_out[kept[i].idx()] = 1;
                        for (const auto w : enamel_.fv_range(kept[i])) next.push_back(w);
                    }
            }
            to_check.swap(next);
        }
    }

    // 7. Where the scan bounds no solid (within 2 t of where it crosses itself, or of where it
    // folds flat onto itself) no dentine fits: the faces still crossing there are left out
    // (NoInside.h), one face of each crossing pair. What crosses elsewhere is kept and counted.
    void leaveOutWhereThereIsNoInside(ToothMesh& dentine, std::vector<char> no_inside, bool scan_crosses_itself,
                                      const std::vector<FacePair>& pairs, const std::vector<FaceHandle>& through,
                                      const std::vector<char>& stays_out) {
        no_inside.resize(enamel_.n_faces(), 0);
        // The corners of the folds, and whether a face has a corner within 2 t of one (only the
        // few faces still crossing are asked, and the folds are sought only when there are some).
        std::vector<glm::dvec3> fold_corners;
        if (!pairs.empty() || !through.empty())
            for (const auto& [f, g] : foldedCorners(enamel_))
                for (const auto face : {f, g})
                    for (const auto v : enamel_.fv_range(face)) fold_corners.push_back(enamel_point_[v.idx()]);
        const double reach = 2.0 * t_high_;
        auto hasNoInside = [&](FaceHandle f) {
            if (no_inside[f.idx()]) return true;
            for (const auto v : enamel_.fv_range(f))
                for (const glm::dvec3& c : fold_corners)
                    if (glm::dot(enamel_point_[v.idx()] - c, enamel_point_[v.idx()] - c) < reach * reach) return true;
            return false;
        };
        std::vector<char> leave_out = stays_out;
        leave_out.resize(enamel_.n_faces(), 0);
        // On a scan that crosses itself, "through the enamel" misses a dentine point that left
        // the solid without crossing it: where the scan's surface is turned inside out (it passes
        // through itself farther off), its inward direction leads out of the solid. There the
        // winding number of the scan (closed by its caps) about the point is below 1, and the
        // faces around it go too. (A vertex of its cut edge lies on a cap, where the winding number
        // is a half: it is not asked.)
        if (scan_crosses_itself && closable_ && queries_->wholeEnamel()) {
            std::vector<char> outside(n_, 0);
            parallelFor(n_, [&](std::size_t begin, std::size_t end) {
                for (std::size_t i = begin; i < end; ++i)
                    if (active_[i] && !enamel_.is_boundary(VertexHandle(int(i)))) outside[i] = queries_->winding(position_[i]) < 1;
            });
            for (const auto f : enamel_.faces())
                for (const auto v : enamel_.fv_range(f))
                    if (outside[v.idx()]) leave_out[f.idx()] = 1;
            out_.outside_the_solid = static_cast<std::size_t>(std::count(outside.begin(), outside.end(), 1));
        }
        std::size_t pairs_kept = 0, through_kept = 0;
        // Of each pair, the face in more of the crossings goes (one face can end several), the
        // lower-numbered one of two in as many: a choice that does not hang on the order in which
        // the pairs were found, nor on which face of a pair came first.
        std::vector<int> crossings_of(enamel_.n_faces(), 0);
        for (const auto& [f, g] : pairs) ++crossings_of[f.idx()], ++crossings_of[g.idx()];
        std::vector<FacePair> ordered = pairs;
        for (auto& [f, g] : ordered)
            if (crossings_of[g.idx()] > crossings_of[f.idx()] || (crossings_of[g.idx()] == crossings_of[f.idx()] && g.idx() < f.idx()))
                std::swap(f, g);
        std::sort(ordered.begin(), ordered.end(), [&](const FacePair& a, const FacePair& b) {
            if (crossings_of[a.first.idx()] != crossings_of[b.first.idx()]) return crossings_of[a.first.idx()] > crossings_of[b.first.idx()];
            return std::make_pair(a.first.idx(), a.second.idx()) < std::make_pair(b.first.idx(), b.second.idx());
        });
        for (const auto& [f, g] : ordered) {
            if (leave_out[f.idx()] || leave_out[g.idx()]) continue;
            if (hasNoInside(f)) leave_out[f.idx()] = 1;
            else if (hasNoInside(g)) leave_out[g.idx()] = 1;
            else ++pairs_kept;
        }
        for (const auto f : through) {
            if (leave_out[f.idx()]) continue;
            if (hasNoInside(f)) leave_out[f.idx()] = 1;
            else ++through_kept;
        }
        keepOneFanAtEachVertex(leave_out);
        out_.left_out_faces = leaveOutFaces(dentine, leave_out);
        if (out_.left_out_faces > 0) left_out_ = std::move(leave_out);
        out_.inherited_crossings = pairs_kept;
        out_.enamel_crossings = through_kept;
    }

    const ToothMesh& enamel_;
    // The enamel's neighbourhoods, which the dentine shares until faces are left out (step 7).
    const std::shared_ptr<const MeshAdjacency> adjacency_owner_;
    const MeshAdjacency& adjacency_;
    const RobustOffsetOptions& options_;
    RobustOffsetReport& out_;
    const LocalEdit* edit_;
    const OffsetState* kept_;  // the last build's directions, rooms and offsets (after an edit)
    const std::size_t n_;
    const std::vector<double> target_;  // t(v), eq. 5
    const glm::dvec3 axis_;
    double t_low_ = 0.0, t_high_ = 0.0;
    double fineness_ = 1.0;  // how much finer than the finest scan the steps were tuned on (>= 1)
    // Rings and smoothing passes of the untangling and the repair, as many on a finer mesh as
    // reach as far in millimetres: rings in proportion to the fineness, passes (which spread
    // like diffusion) to its square.
    int rings(int n) const { return n * int(std::ceil(fineness_ - 1e-9)); }
    int passes(int n) const { return int(std::lround(n * fineness_ * fineness_)); }
    std::vector<glm::dvec3> enamel_point_;
    Aabb bounds_;  // of the enamel
    std::vector<char> margin_;
    std::vector<char> active_;               // recomputed (all, but after an edit)
    std::vector<char> may_repair_;           // after an edit: within 3 t of it
    std::vector<char> warm_;                 // recomputed from where it was (after an edit, away from it)
    std::vector<char> moved_by_edit_;        // after an edit: the vertices it moved
    std::vector<FaceHandle> query_faces_;    // the enamel asked about (empty: all)
    std::vector<FaceHandle> changed_faces_;  // with a recomputed corner
    std::vector<glm::dvec3> position_;       // the dentine's points
    std::vector<glm::dvec3> inward_;
    std::vector<double> room_, offset_;
    // Where each point was last found clear of the enamel, and by how much (toOffset).
    std::vector<glm::dvec3> clear_at_;
    std::vector<double> clear_by_;
    bool closable_ = true;
    std::unique_ptr<EnamelQueries> queries_;
    // The crossings the last resort left (with itself; through the enamel), those of the scan's
    // own crossings left alone aside.
    std::vector<FacePair> left_crossings_;
    std::vector<FaceHandle> left_through_;
    // For the next edit (OffsetState): the faces left out, those around the scan's own crossings.
    std::vector<char> left_out_, no_inside_zone_;
};
}  // namespace

Result<ToothMesh> offsetDentine(const ToothMesh& enamel, const glm::dvec3& height_axis, const EnamelThickness& thickness,
                                const RobustOffsetOptions& options, RobustOffsetReport* report, const LocalEdit* edit,
                                OffsetState* state) {
    const std::size_t n = enamel.n_vertices();
    if (n == 0 || enamel.n_faces() == 0) return makeError("the enamel surface has no faces");
    if (edit && (edit->previous_dentine.n_vertices() != n || edit->previous_enamel.n_vertices() != n))
        return makeError("the edit's previous enamel and dentine do not match the enamel");
    RobustOffsetReport local_report;
    RobustOffsetReport& out = report ? *report : local_report;
    out = {};
    if (edit && edit->previous_state &&
        (edit->previous_state->inward.size() != n || edit->previous_state->room.size() != n ||
         edit->previous_state->offset.size() != n ||
         (!edit->previous_state->left_out.empty() && edit->previous_state->left_out.size() != enamel.n_faces()) ||
         (!edit->previous_state->no_inside_zone.empty() && edit->previous_state->no_inside_zone.size() != enamel.n_faces()) ||
         (edit->previous_state->enamel_tree && edit->previous_state->enamel_tree->size() != enamel.n_faces()) ||
         (edit->previous_state->adjacency && (edit->previous_state->adjacency->vertexCount() != n ||
                                              edit->previous_state->adjacency->faceCount() != enamel.n_faces()))))
        return makeError("the edit's previous state does not match the enamel");
    Stopwatch setup;
    DentineOffset offset(enamel, height_axis, thickness, options, out, edit);
    out.ms.setup = setup.lap();
    return offset.run(state);
}

}  // namespace opal::dentine
