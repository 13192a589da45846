// The cache of walks through teeth's shapes (SurfaceTransport.h, cachedSurfaceTransport): a file
// per walk, named by a hash of everything the walk depends on, holding a second, independent
// hash of the same (a file whose hashes or size differ is ignored and walked again).

#include "opal/optics/SurfaceTransport.h"
#include "opal/util/Paths.h"
#include "CacheFile.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace opal::optics {

namespace {
// FNV-1a over bytes, from two different offsets: two 64-bit hashes of the same input.
class KeyHash {
public:
    void add(const void* data, std::size_t bytes) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < bytes; ++i) {
            a_ = (a_ ^ p[i]) * 1099511628211ull;
            b_ = (b_ ^ p[i]) * 0x100000001b3ull + 0x9E3779B97F4A7C15ull;
        }
    }
    template <class T>
    void add(const std::vector<T>& values) {
        const std::uint64_t n = values.size();
        add(&n, sizeof n);
        if (!values.empty()) add(values.data(), values.size() * sizeof(T));
    }
    void add(double value) { add(&value, sizeof value); }
    std::uint64_t a() const { return a_; }
    std::uint64_t b() const { return b_; }

private:
    std::uint64_t a_ = 1469598103934665603ull, b_ = 0x84222325cbf29ce4ull;
};

constexpr char kMagic[8] = {'O', 'P', 'A', 'L', 'S', 'T', '5', 0};

bool readWalk(const std::filesystem::path& file, const SurfaceTransportKey& key, SurfaceTransport& transport) {
    std::ifstream in(file, std::ios::binary);
    char magic[8];
    std::uint64_t a = 0, b = 0, coefficients = 0;
    if (!in.read(magic, 8) || std::memcmp(magic, kMagic, 8) != 0) return false;
    if (!in.read(reinterpret_cast<char*>(&a), 8) || !in.read(reinterpret_cast<char*>(&b), 8) || a != key.a || b != key.b) return false;
    if (!in.read(reinterpret_cast<char*>(&coefficients), 8) || coefficients != transport.coefficientData().size()) return false;
    return static_cast<bool>(in.read(reinterpret_cast<char*>(transport.coefficientData().data()), std::streamsize(coefficients * 4)));
}

void writeWalk(const std::filesystem::path& file, const SurfaceTransportKey& key, const SurfaceTransport& transport) {
    writeCacheFile(file, [&](std::ofstream& out) {
        const std::uint64_t a = key.a, b = key.b, coefficients = transport.coefficientData().size();
        out.write(kMagic, 8);
        for (std::uint64_t v : {a, b, coefficients}) out.write(reinterpret_cast<const char*>(&v), 8);
        out.write(reinterpret_cast<const char*>(transport.coefficientData().data()), std::streamsize(coefficients * 4));
    });
}
}  // namespace

SurfaceTransportKey surfaceTransportKey(const ToothShape& shape, const Material& material, const std::vector<glm::vec3>& positions,
                                        const std::vector<glm::vec3>& normals, const SurfaceTransportSettings& settings) {
    KeyHash key;
    key.add(shape.enamel.positions), key.add(shape.enamel.indices), key.add(shape.enamel_normals);
    key.add(shape.dentine.positions), key.add(shape.dentine.indices), key.add(shape.dentine_normals);
    key.add(positions), key.add(normals);
    for (const LayerOptics* layer : {&material.enamel, &material.dentine}) {
        key.add(layer->eta), key.add(layer->g);
        for (int c = 0; c < 3; ++c) key.add(layer->sigma_a[c]), key.add(layer->sigma_s[c]);
    }
    key.add(material.saliva ? 1.0 : 0.0), key.add(material.saliva ? material.saliva_eta : 0.0);
    key.add(double(settings.paths)), key.add(double(settings.seed)), key.add(settings.enamel_similarity_g),
        key.add(settings.dentine_similarity_g), key.add(double(settings.outside_bounces));
    return {key.a(), key.b()};
}

namespace {
std::filesystem::path fileOf(const SurfaceTransportKey& key) {
    const std::filesystem::path folder = cacheDirectory("surface-transport");
    if (folder.empty()) return {};
    char name[32];
    std::snprintf(name, sizeof name, "%016llx.bin", static_cast<unsigned long long>(key.a));
    return folder / name;
}
}  // namespace

std::optional<SurfaceTransport> readSurfaceTransport(const SurfaceTransportKey& key, std::size_t points) {
    const std::filesystem::path file = fileOf(key);
    SurfaceTransport transport(points);
    if (file.empty() || !readWalk(file, key, transport)) return std::nullopt;
    return transport;
}

void keepSurfaceTransport(const SurfaceTransportKey& key, const SurfaceTransport& transport) {
    const std::filesystem::path file = fileOf(key);
    if (file.empty()) return;
    writeWalk(file, key, transport);
    // The newest walks only (a walk of a tooth is half a megabyte; every edit and material is
    // another): the oldest go past kKept.
    constexpr std::size_t kKept = 256;
    std::error_code error;
    std::vector<std::pair<std::filesystem::file_time_type, std::filesystem::path>> kept;
    for (const auto& entry : std::filesystem::directory_iterator(file.parent_path(), error))
        if (entry.path().extension() == ".bin") kept.emplace_back(entry.last_write_time(error), entry.path());
    if (kept.size() <= kKept) return;
    std::sort(kept.begin(), kept.end());
    for (std::size_t i = 0; i + kKept < kept.size(); ++i) std::filesystem::remove(kept[i].second, error);
}

SurfaceTransport cachedSurfaceTransport(const ToothShape& shape, const Material& material, const std::vector<glm::vec3>& positions,
                                        const std::vector<glm::vec3>& normals, const SurfaceTransportSettings& settings) {
    const SurfaceTransportKey key = surfaceTransportKey(shape, material, positions, normals, settings);
    if (std::optional<SurfaceTransport> kept = readSurfaceTransport(key, positions.size())) return std::move(*kept);
    SurfaceTransport transport = walkSurfaceTransport(shape, material, positions, normals, settings);
    if (!(settings.cancel && settings.cancel->load())) keepSurfaceTransport(key, transport);
    return transport;
}

}  // namespace opal::optics
