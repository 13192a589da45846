#pragma once
// Seeing the layers: after a frame, the viewport can show, instead of (or beside) the realistic
// image, the enamel's thickness along the view on a colour scale, plain shading of the surface,
// or one term of the shading model alone. Drawn from the textures the frame already has
// (shaders/layer_view.frag), so switching costs no extra render.

#include "opal/render/Renderer.h"

#include <glm/vec3.hpp>

#include <string>
#include <vector>

class QOpenGLFunctions_4_5_Core;

namespace opal {

// SurfaceColour: plain shading in the scan's own colours (a colour intraoral scan) or its label
// colours (a segmented scan, or regions painted by hand), white where it has none.
// WallThickness: how thick the tooth or crown is behind each point, from its surface to the
// opposite wall along the inward normal (layers/InwardChord.h), on the colour scale, red where it
// is thinner than the material allows (a crown's minimal wall).
enum class LayerView { Realistic = 0, EnamelThickness, PlainShading, Term, SurfaceColour, WallThickness };

struct LayerViewChoice {
    LayerView view = LayerView::Realistic;
    std::string term;               // for Term: "enamel_single", ... (ShadingTerm's AOV names)
    double thickness_range_mm = 3.0;  // the top of the thickness colour scale
    bool split = false;             // realistic on the left half, the layer view on the right
    double wall_minimum_mm = 0.5;   // WallThickness: thinner is red (0.5 mm zirconia, 1.0 lithium disilicate)
};

// The terms the shading pass writes out alone, as "aov.NAME" textures, with their labels.
struct TermName {
    std::string name, label;
};
const std::vector<TermName>& shadingTermNames();

// The colour scale of the thickness map (viridis), t in [0,1] to sRGB code values in [0,1]: the
// CPU twin of shaders/include/colour_map.glsl, for legends and tests.
glm::vec3 viridis(double t);

class LayerViewPresenter {
public:
    Status initialise(QOpenGLFunctions_4_5_Core& gl, const ShaderLibrary& shaders);
    // Draws the view into `framebuffer` (the frame's size), over the columns from x_begin on.
    // The renderer's textures are those of the frame it rendered last.
    void draw(QOpenGLFunctions_4_5_Core& gl, const Renderer& renderer, const LayerViewChoice& choice,
              const glm::vec3& eye, double exposure_stops, unsigned framebuffer, int width, int height, int x_begin);
    void release(QOpenGLFunctions_4_5_Core& gl);

private:
    unsigned program_ = 0;
    unsigned vertex_array_ = 0;
};

}  // namespace opal
