// Draws a cross-section of each tooth of a scan and of its dentine, for looking at where the
// dentine lies: the plane contains the tooth's height axis and its widest axis and passes
// through the centre of its bounding box. Enamel in white, dentine in orange, crown up.
//   build/release/bin/opal-cross-section SCAN OUT.png [robust|scaling|DENTINE.ply] [SIZE] [OFFSET]
// OFFSET moves the plane along its normal, as a fraction of the tooth's depth (default 0).

#include "opal/app/SceneLoading.h"
#include "opal/io/Image.h"
#include "opal/layers/ToothFrame.h"
#include "opal/mesh/MeshGeometry.h"
#include "opal/plugin/PluginRegistry.h"
#include "opal/util/Paths.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace {
using Segment = std::array<glm::dvec2, 2>;

// The segments where the plane {p : dot(p - origin, normal) = 0} cuts the mesh, in the frame's
// (x, y) coordinates.
std::vector<Segment> section(const opal::ToothMesh& mesh, const opal::layers::ToothFrame& frame, const glm::dvec3& origin) {
    std::vector<Segment> segments;
    for (const auto f : mesh.faces()) {
        std::array<glm::dvec3, 3> p;
        std::array<double, 3> side;
        int k = 0;
        for (const auto v : mesh.fv_range(f)) {
            p[k] = opal::toGlm(mesh.point(v));
            side[k] = glm::dot(p[k] - origin, frame.z_axis);
            ++k;
        }
        std::vector<glm::dvec2> cut;
        for (int a = 0; a < 3; ++a) {
            const int b = (a + 1) % 3;
            if ((side[a] < 0.0) == (side[b] < 0.0)) continue;
            const glm::dvec3 q = p[a] + (side[a] / (side[a] - side[b])) * (p[b] - p[a]);
            cut.push_back({glm::dot(q, frame.x_axis), glm::dot(q, frame.y_axis)});
        }
        if (cut.size() == 2) segments.push_back({cut[0], cut[1]});
    }
    return segments;
}

void drawLine(opal::FloatImage& image, glm::dvec2 a, glm::dvec2 b, const std::array<float, 3>& colour) {
    const int steps = std::max(1, int(std::ceil(2.0 * glm::length(b - a))));
    for (int s = 0; s <= steps; ++s) {
        const glm::dvec2 p = a + (b - a) * (double(s) / steps);
        for (int dy = 0; dy <= 1; ++dy)
            for (int dx = 0; dx <= 1; ++dx) {
                const int x = int(p.x) + dx, y = int(p.y) + dy;
                if (x < 0 || y < 0 || x >= image.width || y >= image.height) continue;
                float* pixel = &image.pixels[(std::size_t(y) * image.width + x) * 4];
                for (int c = 0; c < 3; ++c) pixel[c] = colour[c];
                pixel[3] = 1.0f;
            }
    }
}
}  // namespace

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: %s SCAN OUT.png [robust|scaling|DENTINE.ply] [SIZE] [OFFSET]\n", argv[0]);
        return 2;
    }
    const std::string method = argc > 3 ? argv[3] : "robust";
    const int size = argc > 4 ? std::max(64, std::atoi(argv[4])) : 800;
    const double offset = argc > 5 ? std::atof(argv[5]) : 0.0;
    opal::PluginRegistry plugins;
    plugins.discover(opal::pluginSearchPath());
    std::vector<opal::Tooth> teeth;
    if (auto imported = opal::importScans(plugins, {argv[1]}, teeth); !imported) {
        std::fprintf(stderr, "%s\n", imported.error().c_str());
        return 1;
    }
    // A method, or a dentine surface to read (of a scan that holds one tooth).
    const bool from_file = std::filesystem::exists(method);
    if (auto built = from_file ? opal::loadDentineMesh(plugins, method, teeth.front()) : opal::buildDentine(plugins, teeth, method);
        !built) {
        std::fprintf(stderr, "%s\n", built.error().c_str());
        return 1;
    }
    // The largest tooth's frame and plane.
    const auto largest = std::max_element(teeth.begin(), teeth.end(), [](const auto& a, const auto& b) {
        return a.enamel().n_faces() < b.enamel().n_faces();
    });
    const opal::layers::ToothFrame frame = opal::layers::toothFrame(largest->enamel(), largest->heightAxis());
    const glm::dvec3 centre = 0.5 * (frame.min + frame.max) + glm::dvec3(0.0, 0.0, offset * frame.extent().z);
    const glm::dvec3 origin = frame.fromFrame(centre);
    const double span = 1.1 * std::max(frame.extent().x, frame.extent().y);
    opal::FloatImage image{size, size, 4, std::vector<float>(std::size_t(size) * size * 4, 0.0f)};
    for (std::size_t i = 3; i < image.pixels.size(); i += 4) image.pixels[i] = 1.0f;
    auto toPixel = [&](const glm::dvec2& q) {
        return glm::dvec2((q.x - centre.x) / span * size + 0.5 * size, (centre.y - q.y) / span * size + 0.5 * size);
    };
    for (const auto& tooth : teeth) {
        for (const auto& s : section(tooth.enamel(), frame, origin)) drawLine(image, toPixel(s[0]), toPixel(s[1]), {1, 1, 1});
        if (tooth.hasDentine())
            for (const auto& s : section(*tooth.dentineShared(), frame, origin))
                drawLine(image, toPixel(s[0]), toPixel(s[1]), {1.0f, 0.55f, 0.1f});
    }
    if (auto written = opal::writeImage(argv[2], image); !written) {
        std::fprintf(stderr, "%s\n", written.error().c_str());
        return 1;
    }
    std::printf("%s\n", argv[2]);
    return 0;
}
