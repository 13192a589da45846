#pragma once
// The layered slab's and ball's responses (optics/LayeredSlab.h) tabulated for the shading pass,
// once per material:
//  - the slab by the enamel's thickness e over the dentine and the dentine's thickness D along
//    the view: the shares of diffuse light that come back out of the front after scattering in
//    the enamel alone and after entering the dentine, and the share that goes through. With no
//    dentine (D = 0) the slab is all enamel, 2e thick: the incisal edge, a thin rim.
//  - the ball by e and the radius of curvature: the same shares where the tooth curves round its
//    dentine (what it sends out on the side it was lit from, and from the far side).
//
// The pass reads it under the environment's irradiance E (blurred over the slab's own exit
// profile, the 12 taps):  L = table(e, D) E / pi * (1 - F(cos_view)) / (1 - F_diffuse),
// the last factor the angular spread of light leaving a smooth dielectric, normalised so that
// the exitance is table * E. Samples lie on a square-root scale (dense at thin layers).

#include "opal/optics/LayeredSlab.h"
#include "opal/scene/Material.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <optional>
#include <vector>

namespace opal::optics {

struct LayeredTransportTable {
    static constexpr int enamel_samples = 12;
    static constexpr int dentine_samples = 7;
    static constexpr double max_enamel_mm = 3.0;
    static constexpr double max_dentine_mm = 8.0;
    static constexpr double min_enamel_mm = 0.05;  // the first sample; thinner layers read it
    static constexpr int radius_samples = 7;        // on a log2 scale from min to max
    static constexpr double min_radius_mm = 2.0;
    static constexpr double max_radius_mm = 32.0;

    // Indexed [d * enamel_samples + e].
    std::vector<glm::vec3> reflected_enamel, reflected_dentine, transmitted;
    // Indexed [r * enamel_samples + e]: BallPart's share, <P1> and <P2> of each of the ball's three
    // parts (near, enamel alone; near, through the dentine; far), nine in all.
    std::array<std::vector<glm::vec3>, 9> ball;
    double diffuse_front_transmittance = 1.0;  // 1 - F_diffuse of the front face (coat included)
    // The flux-weighted mean exit cosine of the light a ball of a crown's size sends out (green; a
    // 6 mm ball under 1.3 mm of enamel, all its parts together), for its spread over the
    // directions (LayeredSlab.h, exitSpread), and the front face's moments that needs. One spread
    // for all the parts: without absorption theirs sum to the front face's own, as a white furnace
    // needs in every direction.
    double exit_cosine = 0.0;
    std::array<double, 3> front_face_moments{};

    // The exit profile as 12 taps in the tangent plane: each stands for a ring of the light that
    // enters at one point and leaves elsewhere (enamel of 1 mm over thick dentine); its weights,
    // per channel, are the ring's share, summing to 1.
    std::array<glm::vec2, 12> tap_offset_mm{};
    std::array<glm::vec3, 12> tap_weight{};
    double kernel_radius_mm = 0.0;

    static double enamelAt(int i);   // the thickness of sample i
    static double dentineAt(int j);
    static double radiusAt(int j);

    // Bilinear in the samples' square-root coordinates, as the GPU's filtering reads them.
    struct Entry {
        glm::dvec3 reflected_enamel, reflected_dentine, transmitted;
    };
    Entry lookUp(double enamel_mm, double dentine_mm) const;
    // The nine of `ball`, in its order.
    std::array<glm::dvec3, 9> lookUpBall(double enamel_mm, double radius_mm) const;
};

// How the table walks a slab of `enamel_mm`: through the similarity relation (SlabWalkSettings)
// with enamel at g* = 0.9 where it is thicker than 0.6 mm, dentine at 0.8.
SlabWalkSettings tableWalkSettings(int paths, double enamel_mm);

struct TransportTableSettings {
    int paths = 2048;          // per sample and channel
    int profile_paths = 8192;  // per channel
};

LayeredTransportTable buildLayeredTransportTable(const Material& material, const TransportTableSettings& settings = {});

// buildLayeredTransportTable with the default settings, remembered: the last few tables of this
// process, and on disk under $OPAL_CACHE_DIR (or $XDG_CACHE_HOME/opal, ~/.cache/opal) by a hash of
// the optics, so that a material is walked once per machine. The walk is deterministic, so a
// table read back is the one the walk would give. An unreadable or unwritable cache is skipped.
LayeredTransportTable layeredTransportTableFor(const Material& material);

// Without waiting, for a viewport that must not freeze while a slider moves: the table if it is
// remembered or on disk; otherwise nothing, and the walk is started on a thread of its own (one
// walk at a time: asked for another material meanwhile, it walks the newest one next).
std::optional<LayeredTransportTable> layeredTransportTableIfReady(const Material& material);

// Whether layeredTransportTableIfReady would answer at once.
bool layeredTransportTableReady(const Material& material);

}  // namespace opal::optics
