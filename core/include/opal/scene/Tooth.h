#pragma once

#include "opal/mesh/MeshGeometry.h"
#include "opal/mesh/ToothMesh.h"
#include "opal/scene/ToothKind.h"

#include <glm/vec3.hpp>

#include <memory>
#include <string>

namespace opal {

// The enamel thickness range of eq. 5 (mm): t_min at the cervical end, t_max at the crown.
struct EnamelThickness {
    double t_min_mm = 0.5;
    double t_max_mm = 2.0;
};

// One tooth (or one connected part of a merged scan): its enamel surface and what the layer
// model needs to know about it. The mesh is shared and immutable once in the scene, so a
// renderer or a worker can hold it while the user edits a copy.
class Tooth {
public:
    Tooth(std::string name, std::shared_ptr<const ToothMesh> enamel, ToothType type, Jaw jaw);

    const std::string& name() const { return name_; }
    const ToothMesh& enamel() const { return *enamel_; }
    std::shared_ptr<const ToothMesh> enamelShared() const { return enamel_; }

    ToothType type() const { return type_; }
    Jaw jaw() const { return jaw_; }
    void setType(ToothType type) { type_ = type; }
    void setJaw(Jaw jaw) { jaw_ = jaw; }

    // Unit vector from the cervical end towards the occlusal or incisal end.
    const glm::dvec3& heightAxis() const { return height_axis_; }
    bool heightAxisOverridden() const { return height_axis_overridden_; }
    void overrideHeightAxis(const glm::dvec3& axis);
    void resetHeightAxis();

    const Aabb& bounds() const { return bounds_; }
    const glm::dvec3& barycentre() const { return barycentre_; }
    std::size_t triangleCount() const { return enamel_->n_faces(); }

    const EnamelThickness& enamelThickness() const { return enamel_thickness_; }
    void setEnamelThickness(const EnamelThickness& thickness) { enamel_thickness_ = thickness; }

    // The inner surface. When it is the image of the enamel (the paper's scaling), vertex i of
    // the dentine belongs to vertex i of the enamel, which is the enamel-to-dentine map of the
    // first render pass; a dentine of its own (from a CT scan) is mapped by nearest point.
    // Empty until a dentine has been built or loaded.
    enum class DentineCorrespondence { VertexForVertex = 1, Separate };
    std::shared_ptr<const ToothMesh> dentineShared() const { return dentine_; }
    bool hasDentine() const { return dentine_ != nullptr; }
    DentineCorrespondence dentineCorrespondence() const { return dentine_correspondence_; }
    bool dentineMatchesEnamel() const;
    void setDentine(std::shared_ptr<const ToothMesh> dentine, DentineCorrespondence correspondence) {
        dentine_ = std::move(dentine);
        dentine_correspondence_ = correspondence;
    }

    // The same tooth with another enamel surface, as an edit makes it: name, type, jaw, enamel
    // thickness and dentine method are kept, and so is the height axis (an edit should not turn
    // the tooth over; a rotation passes the turned axis). The bounds follow the new surface. It
    // has no dentine until one is built for it.
    Tooth withEnamel(std::shared_ptr<const ToothMesh> enamel) const;
    Tooth withEnamel(std::shared_ptr<const ToothMesh> enamel, const glm::dvec3& height_axis) const;

    // A tooth, or gingiva or a cast base in a merged scan (no layers, no dentine).
    SurfaceRole role() const { return role_; }
    void setRole(SurfaceRole role) { role_ = role; }
    bool isTooth() const { return role_ == SurfaceRole::Tooth; }

    // How this tooth's dentine is made: a dentine-builder plugin's method ("robust", "scaling").
    const std::string& dentineMethod() const { return dentine_method_; }
    void setDentineMethod(std::string method) { dentine_method_ = std::move(method); }

    bool hasVertexColours() const { return has_vertex_colours_; }
    bool hasFaceColours() const { return has_face_colours_; }
    void setColourFlags(bool vertex, bool face) { has_vertex_colours_ = vertex; has_face_colours_ = face; }

private:
    std::string name_;
    std::shared_ptr<const ToothMesh> enamel_;
    std::shared_ptr<const ToothMesh> dentine_;
    DentineCorrespondence dentine_correspondence_ = DentineCorrespondence::Separate;
    EnamelThickness enamel_thickness_;
    ToothType type_;
    Jaw jaw_;
    glm::dvec3 height_axis_{0.0, 1.0, 0.0};
    bool height_axis_overridden_ = false;
    Aabb bounds_;
    glm::dvec3 barycentre_{0.0};
    bool has_vertex_colours_ = false;
    bool has_face_colours_ = false;
    std::string dentine_method_ = "robust";
    SurfaceRole role_ = SurfaceRole::Tooth;
};

// The automatic height axis: for a crown shell open at the cervical margin, the normal of the
// margin loop turned towards the crown; for a closed tooth, the principal axis of the surface
// with the crown end chosen as the end where the surface is wider (roots taper).
glm::dvec3 estimateHeightAxis(const ToothMesh& mesh);

}  // namespace opal
