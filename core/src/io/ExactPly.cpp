#include "opal/io/ExactPly.h"

#include "opal/io/FileChecks.h"

#include <charconv>
#include <cmath>
#include <cstring>
#include <exception>
#include <fstream>
#include <sstream>

namespace opal {

namespace {
// Each vertex: x y z nx ny nz (float32), red green blue alpha (uint8); each face: a uint8 3,
// three int32 corners and its red green blue alpha (uint8).
constexpr std::size_t vertex_bytes = 6 * 4 + 4;
constexpr std::size_t face_bytes = 1 + 3 * 4 + 4;

std::string header(std::size_t vertices, std::size_t faces) {
    std::ostringstream out;
    out << "ply\nformat binary_little_endian 1.0\ncomment written by Opal for a session\n"
        << "element vertex " << vertices << "\n"
        << "property float x\nproperty float y\nproperty float z\n"
        << "property float nx\nproperty float ny\nproperty float nz\n"
        << "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n"
        << "element face " << faces << "\nproperty list uchar int vertex_indices\n"
        << "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\nend_header\n";
    return out.str();
}

template <typename T>
void append(std::string& bytes, const T& value) {
    bytes.append(reinterpret_cast<const char*>(&value), sizeof value);
}
}  // namespace

std::string exactPlyBytes(const ToothMesh& mesh) {
    std::string bytes = header(mesh.n_vertices(), mesh.n_faces());
    bytes.reserve(bytes.size() + mesh.n_vertices() * vertex_bytes + mesh.n_faces() * face_bytes);
    for (const auto v : mesh.vertices()) {
        const auto& p = mesh.point(v);
        const auto n = mesh.has_vertex_normals() ? mesh.normal(v) : ToothMesh::Normal(0, 0, 0);
        const auto c = mesh.has_vertex_colors() ? mesh.color(v) : ToothMesh::Color(255, 255, 255, 255);
        for (int i = 0; i < 3; ++i) append(bytes, p[i]);
        for (int i = 0; i < 3; ++i) append(bytes, n[i]);
        for (int i = 0; i < 4; ++i) append(bytes, c[i]);
    }
    for (const auto f : mesh.faces()) {
        append(bytes, std::uint8_t{3});
        for (const auto v : mesh.fv_range(f)) append(bytes, static_cast<std::int32_t>(v.idx()));
        const auto c = mesh.has_face_colors() ? mesh.color(f) : ToothMesh::Color(255, 255, 255, 255);
        for (int i = 0; i < 4; ++i) append(bytes, c[i]);
    }
    return bytes;
}

Result<ToothMesh> readExactPly(const std::filesystem::path& file) {
    const std::string name = displayName(file);
    auto size = checkReadableFile(file);
    if (!size) return makeError(size.error());
    std::ifstream in(file, std::ios::binary);
    std::string bytes(static_cast<std::size_t>(*size), '\0');
    in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (static_cast<std::size_t>(in.gcount()) != bytes.size()) return makeError(name + ": cannot be read to its end");

    const std::string end_marker = "end_header\n";
    const auto end = bytes.find(end_marker);
    if (bytes.compare(0, 4, "ply\n") != 0 || end == std::string::npos || end > 4096)
        return makeError(name + ": not a mesh of an Opal session (no PLY header)");
    std::size_t vertices = 0, faces = 0;
    {
        std::istringstream lines(bytes.substr(0, end));
        std::string line;
        // The counts as written: digits only (a fuzzer found the exception a bad one threw).
        auto countAfter = [&](const std::string& prefix, std::size_t& count) {
            if (line.rfind(prefix, 0) != 0) return;
            const char* first = line.data() + prefix.size();
            const char* last = line.data() + line.size();
            if (std::from_chars(first, last, count).ptr != last) count = 0;
        };
        while (std::getline(lines, line)) {
            countAfter("element vertex ", vertices);
            countAfter("element face ", faces);
        }
    }
    // Only the layout this file writes: the header must be the very one it would write.
    if (bytes.compare(0, end + end_marker.size(), header(vertices, faces)) != 0)
        return makeError(name + ": not a mesh of an Opal session (its PLY layout is another one)");
    const std::size_t body = end + end_marker.size();
    if (vertices > (bytes.size() - body) / vertex_bytes ||
        faces > (bytes.size() - body - vertices * vertex_bytes) / face_bytes ||
        bytes.size() != body + vertices * vertex_bytes + faces * face_bytes)
        return makeError(name + ": the file's size does not match its " + std::to_string(vertices) + " vertices and " +
                         std::to_string(faces) + " triangles (truncated?)");

    ToothMesh mesh;
    const char* at = bytes.data() + body;
    auto take = [&](auto& value) {
        std::memcpy(&value, at, sizeof value);
        at += sizeof value;
    };
    for (std::size_t i = 0; i < vertices; ++i) {
        ToothMesh::Point p;
        ToothMesh::Normal n;
        ToothMesh::Color c;
        for (int k = 0; k < 3; ++k) take(p[k]);
        for (int k = 0; k < 3; ++k) take(n[k]);
        for (int k = 0; k < 4; ++k) take(c[k]);
        if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
            return makeError(name + ": vertex " + std::to_string(i) + " is not a finite point");
        const auto v = mesh.add_vertex(p);
        mesh.set_normal(v, n);
        mesh.set_color(v, c);
    }
    for (std::size_t i = 0; i < faces; ++i) {
        std::uint8_t corners = 0;
        take(corners);
        std::int32_t index[3];
        for (auto& k : index) take(k);
        ToothMesh::Color colour;
        for (int k = 0; k < 4; ++k) take(colour[k]);
        if (corners != 3) return makeError(name + ": triangle " + std::to_string(i) + " has " + std::to_string(corners) + " corners");
        for (const auto k : index)
            if (k < 0 || static_cast<std::size_t>(k) >= vertices)
                return makeError(name + ": triangle " + std::to_string(i) + " has the corner " + std::to_string(k) +
                                 ", not one of the " + std::to_string(vertices) + " vertices");
        if (index[0] == index[1] || index[1] == index[2] || index[0] == index[2])
            return makeError(name + ": triangle " + std::to_string(i) + " names one corner twice");
        // OpenMesh throws on some faces it cannot join to the surface (a fuzzer found one).
        OpenMesh::FaceHandle face;
        try {
            face = mesh.add_face(OpenMesh::VertexHandle(index[0]), OpenMesh::VertexHandle(index[1]),
                                 OpenMesh::VertexHandle(index[2]));
        } catch (const std::exception&) {
        }
        if (!face.is_valid())
            return makeError(name + ": triangle " + std::to_string(i) + " does not fit the surface (not a manifold)");
        mesh.set_color(face, colour);
    }
    mesh.request_face_normals();
    mesh.update_face_normals();
    return mesh;
}

}  // namespace opal
