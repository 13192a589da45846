#include "NoInside.h"

#include <algorithm>

namespace opal::dentine {

std::vector<std::pair<ToothMesh::FaceHandle, ToothMesh::FaceHandle>> foldedCorners(const ToothMesh& mesh, double cosine) {
    std::vector<std::pair<ToothMesh::FaceHandle, ToothMesh::FaceHandle>> folded;
    std::vector<std::pair<ToothMesh::FaceHandle, OpenMesh::Vec3f>> around;
    for (const auto v : mesh.vertices()) {
        around.clear();
        for (const auto f : mesh.vf_range(v)) {
            const OpenMesh::Vec3f n = mesh.calc_face_normal(f);
            for (const auto& [g, m] : around)
                if (OpenMesh::dot(n, m) < cosine * n.norm() * m.norm()) folded.emplace_back(f, g);
            around.emplace_back(f, n);
        }
    }
    return folded;
}

std::size_t leaveOutFaces(ToothMesh& mesh, std::vector<char>& leave_out) {
    leave_out.resize(mesh.n_faces(), 0);
    if (std::find(leave_out.begin(), leave_out.end(), 1) == leave_out.end()) return 0;
    // The gaps around a vertex: where a face around it is followed by none (left out, or the
    // mesh's own boundary). A sheet's cut that meets itself at a vertex gives it two already.
    auto gapsAround = [&](ToothMesh::VertexHandle v, bool with_left_out, int& kept) {
        int gaps = 0;
        bool previous_kept = false, first_kept = false, first = true;
        kept = 0;
        for (const auto h : mesh.voh_range(v)) {
            const auto f = mesh.face_handle(h);
            const bool here = f.is_valid() && !(with_left_out && leave_out[std::size_t(f.idx())]);
            if (first) first_kept = here, first = false;
            else if (previous_kept && !here) ++gaps;
            kept += here;
            previous_kept = here;
        }
        if (previous_kept && !first_kept) ++gaps;
        return gaps;
    };
    // A vertex is manifold when the faces around it form one fan: once some are left out, there
    // is at most one gap. Where a vertex would keep more fans than it had, its remaining faces go
    // too, which can leave its neighbours with more; it ends, since every pass leaves out more.
    for (bool again = true; again;) {
        again = false;
        for (const auto v : mesh.vertices()) {
            int kept = 0, had = 0;
            const int gaps = gapsAround(v, true, kept);
            if (gaps <= 1 || kept == 0 || gaps <= gapsAround(v, false, had)) continue;
            for (const auto f : mesh.vf_range(v)) leave_out[std::size_t(f.idx())] = 1;
            again = true;
        }
    }
    // A new mesh of the same vertices and the faces kept, added in their order (OpenMesh's
    // garbage collection would fill each gap with the last face).
    ToothMesh kept;
    for (const auto v : mesh.vertices()) {
        const auto w = kept.add_vertex(mesh.point(v));
        kept.set_normal(w, mesh.normal(v));
        kept.set_color(w, mesh.color(v));
    }
    std::size_t count = 0;
    for (const auto f : mesh.faces()) {
        ToothMesh::VertexHandle corners[3];
        int k = 0;
        for (const auto v : mesh.fv_range(f)) corners[k++] = v;
        const auto g = leave_out[std::size_t(f.idx())] ? ToothMesh::FaceHandle() : kept.add_face(corners[0], corners[1], corners[2]);
        if (!g.is_valid()) {
            ++count;
            continue;
        }
        kept.set_normal(g, mesh.normal(f));
        kept.set_color(g, mesh.color(f));
    }
    mesh = std::move(kept);
    return count;
}

}  // namespace opal::dentine
