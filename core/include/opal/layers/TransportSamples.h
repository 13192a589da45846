#pragma once
// Where the light transport through the tooth's shape (optics/SurfaceTransport.h) is walked, and
// how the scan's vertices read it: a few thousand of the scan's own vertices, about evenly spread,
// and for every vertex a weighted mean of the samples round it (which also averages out the
// walks' noise, each sample's own).
//
// What leaves the surface after scattering through enamel and dentine varies over a millimetre,
// not over a scan's tenths: walking every vertex of a 500k-triangle scan would cost a hundred
// times what it shows. The samples are vertices of the scan, so that each walk starts on the
// surface it walks through (a vertex of a simplified copy may stand a tenth of a millimetre off
// it, outside the enamel). A vertex reads only samples that face its way, so that the two sides
// of a thin incisal edge, a few tenths apart, keep their own light.

#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace opal::layers {

struct TransportSamples {
    std::vector<std::uint32_t> vertices;  // the sampled vertices, indices into the positions given
    double spacing_mm = 0.0;              // the grid cell they were chosen in
    // Per vertex, up to kNeighbours samples (indices into `vertices`) and their weights (summing to 1).
    static constexpr int kNeighbours = 16;
    std::vector<std::array<std::uint32_t, kNeighbours>> nearest;
    std::vector<std::array<float, kNeighbours>> weights;
};

// About `count` samples over the surface of these vertices (normals unit or zero), one per cell
// of a grid whose cells the surface crosses about `count` times: in each cell the vertex nearest
// its centre. `area_mm2` is the surface's area.
TransportSamples chooseTransportSamples(const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& normals,
                                        double area_mm2, std::size_t count);

// Per vertex, the weighted mean of the samples' values.
template <class T>
std::vector<T> interpolateSamples(const TransportSamples& samples, const std::vector<T>& at_samples) {
    std::vector<T> out(samples.nearest.size(), T(0));
    for (std::size_t v = 0; v < samples.nearest.size(); ++v)
        for (int k = 0; k < TransportSamples::kNeighbours; ++k)
            if (samples.weights[v][k] > 0.f) out[v] += samples.weights[v][k] * at_samples[samples.nearest[v][k]];
    return out;
}

}  // namespace opal::layers
