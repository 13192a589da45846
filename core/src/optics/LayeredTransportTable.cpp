#include "opal/optics/LayeredTransportTable.h"
#include "opal/util/Paths.h"
#include "CacheFile.h"

#include "opal/optics/LayeredSlab.h"
#include "opal/util/ParallelFor.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <list>
#include <mutex>
#include <numbers>
#include <random>
#include <thread>
#include <string>

namespace opal::optics {

// Against the walk with Table 1's own g (0.96, 0.93) every share moves by under 4%
// (tests/optics), for a third of the steps. Thin enamel keeps its own phase function: light
// crosses it in a few events, where the shape of the lobe and not only its reduced coefficient
// decides what gets trapped (at g* = 0.9 a 0.25 mm edge would reflect 7% less), and its walks are
// short anyway.
SlabWalkSettings tableWalkSettings(int paths, double enamel_mm) {
    SlabWalkSettings settings;
    settings.paths = paths;
    settings.enamel_similarity_g = enamel_mm > 0.6 ? 0.8 : -1.0;
    settings.dentine_similarity_g = 0.5;
    return settings;
}

namespace {

double sampleScale(int i, int samples, double max) {
    const double x = static_cast<double>(i) / (samples - 1);
    return max * x * x;
}

// Where a thickness falls between the samples: index and fraction, on the square-root scale.
std::pair<int, double> locate(double value, int samples, double max) {
    const double x = std::sqrt(std::clamp(value / max, 0.0, 1.0)) * (samples - 1);
    const int i = std::min(static_cast<int>(x), samples - 2);
    return {i, x - i};
}

constexpr int profile_rings = 64;
constexpr double profile_radius_mm = 12.0;
}  // namespace

double LayeredTransportTable::enamelAt(int i) { return min_enamel_mm + sampleScale(i, enamel_samples, max_enamel_mm - min_enamel_mm); }

double LayeredTransportTable::dentineAt(int j) { return sampleScale(j, dentine_samples, max_dentine_mm); }

double LayeredTransportTable::radiusAt(int j) {
    return min_radius_mm * std::pow(max_radius_mm / min_radius_mm, static_cast<double>(j) / (radius_samples - 1));
}

LayeredTransportTable::Entry LayeredTransportTable::lookUp(double enamel_mm, double dentine_mm) const {
    // (Plain names, not structured bindings: clang 14 does not let lambdas capture those.)
    const std::pair<int, double> enamel = locate(enamel_mm - min_enamel_mm, enamel_samples, max_enamel_mm - min_enamel_mm);
    const std::pair<int, double> dentine = locate(dentine_mm, dentine_samples, max_dentine_mm);
    const int i = enamel.first, j = dentine.first;
    const double fe = enamel.second, fd = dentine.second;
    auto mix = [&](const std::vector<glm::vec3>& table) {
        auto at = [&](int di, int dj) { return glm::dvec3(table[(j + dj) * enamel_samples + i + di]); };
        return (1.0 - fd) * ((1.0 - fe) * at(0, 0) + fe * at(1, 0)) + fd * ((1.0 - fe) * at(0, 1) + fe * at(1, 1));
    };
    return {mix(reflected_enamel), mix(reflected_dentine), mix(transmitted)};
}

std::array<glm::dvec3, 9> LayeredTransportTable::lookUpBall(double enamel_mm, double radius_mm) const {
    const std::pair<int, double> enamel = locate(enamel_mm - min_enamel_mm, enamel_samples, max_enamel_mm - min_enamel_mm);
    const int i = enamel.first;
    const double fe = enamel.second;
    const double x = std::clamp(std::log2(std::max(radius_mm, 1e-9) / min_radius_mm) / std::log2(max_radius_mm / min_radius_mm), 0.0, 1.0) *
                     (radius_samples - 1);
    const int j = std::min(static_cast<int>(x), radius_samples - 2);
    const double fr = x - j;
    auto mix = [&](const std::vector<glm::vec3>& table) {
        auto at = [&](int di, int dj) { return glm::dvec3(table[(j + dj) * enamel_samples + i + di]); };
        return (1.0 - fr) * ((1.0 - fe) * at(0, 0) + fe * at(1, 0)) + fr * ((1.0 - fe) * at(0, 1) + fe * at(1, 1));
    };
    std::array<glm::dvec3, 9> values;
    for (int k = 0; k < 9; ++k) values[k] = mix(ball[k]);
    return values;
}

LayeredTransportTable buildLayeredTransportTable(const Material& material, const TransportTableSettings& settings) {
    LayeredTransportTable table;
    constexpr int samples = LayeredTransportTable::enamel_samples * LayeredTransportTable::dentine_samples;
    table.reflected_enamel.assign(samples, glm::vec3(0.f));
    table.reflected_dentine.assign(samples, glm::vec3(0.f));
    table.transmitted.assign(samples, glm::vec3(0.f));
    constexpr int ball_samples = LayeredTransportTable::enamel_samples * LayeredTransportTable::radius_samples;
    for (auto& part : table.ball) part.assign(ball_samples, glm::vec3(0.f));
    const std::array<SlabChannel, 3> channels = {slabChannel(material, 0), slabChannel(material, 1), slabChannel(material, 2)};
    table.diffuse_front_transmittance = frontFaceDiffuseTransmittance(channels[0]);
    table.front_face_moments = frontFaceMoments(channels[1]);

    // Every slab and ball of every channel is one task, one more for each channel's exit
    // profile, and one for the exit directions.
    std::array<std::vector<double>, 3> profiles;
    parallelTasks(3 * (samples + ball_samples) + 6, [&](std::size_t task) {
        const int c = static_cast<int>(task % 3);
        int k = static_cast<int>(task / 3);
        if (k >= samples && k < samples + ball_samples) {
            k -= samples;
            const int i = k % LayeredTransportTable::enamel_samples, j = k / LayeredTransportTable::enamel_samples;
            const double e = LayeredTransportTable::enamelAt(i);
            const BallResponse r = simulateBall(channels[c], e, LayeredTransportTable::radiusAt(j), tableWalkSettings(settings.paths, e));
            const BallPart* parts[3] = {&r.near_enamel, &r.near_dentine, &r.far};
            for (int part = 0; part < 3; ++part) {
                table.ball[3 * part][k][c] = static_cast<float>(parts[part]->share);
                table.ball[3 * part + 1][k][c] = static_cast<float>(parts[part]->p1);
                table.ball[3 * part + 2][k][c] = static_cast<float>(parts[part]->p2);
            }
            return;
        }
        if (k == samples + ball_samples + 1) {
            // The exit directions of a ball of a crown's size, green.
            if (c != 1) return;
            const BallResponse r = simulateBall(channels[c], 1.3, 6.0, tableWalkSettings(4 * settings.paths, 1.3));
            const BallPart* parts[3] = {&r.near_enamel, &r.near_dentine, &r.far};
            double share = 0.0, cosine = 0.0;
            for (const BallPart* part : parts) share += part->share, cosine += part->share * part->exit_cosine;
            table.exit_cosine = share > 0.0 ? cosine / share : 0.0;
            return;
        }
        if (k == samples + ball_samples) {
            SlabWalkSettings walk = tableWalkSettings(settings.profile_paths, 1.0);
            walk.seed = 7;
            profiles[c] = slabExitProfile(channels[c], 1.0, profile_radius_mm, profile_rings, walk);
            return;
        }
        const int i = k % LayeredTransportTable::enamel_samples, j = k / LayeredTransportTable::enamel_samples;
        const SlabResponse r = simulateSlab(channels[c], LayeredTransportTable::enamelAt(i), LayeredTransportTable::dentineAt(j),
                                            tableWalkSettings(settings.paths, LayeredTransportTable::enamelAt(i)));
        table.reflected_enamel[k][c] = static_cast<float>(r.reflected_enamel);
        table.reflected_dentine[k][c] = static_cast<float>(r.reflected_dentine);
        table.transmitted[k][c] = static_cast<float>(r.transmitted);
    });

    // Twelve rings of equal share of the green channel's exit profile out to where 98% of it has
    // left; each tap at the ring's median radius, a golden-angle turn from the last; its weights
    // the ring's share in each channel, the far tail given to the last ring.
    const double ring_width = profile_radius_mm / profile_rings;
    std::array<double, profile_rings + 1> cumulative{};
    for (int r = 0; r < profile_rings; ++r) cumulative[r + 1] = cumulative[r] + profiles[1][r];
    auto radiusAt = [&](double share) {
        for (int r = 0; r < profile_rings; ++r)
            if (cumulative[r + 1] >= share) {
                const double within = profiles[1][r] > 0.0 ? (share - cumulative[r]) / profiles[1][r] : 0.0;
                return (r + within) * ring_width;
            }
        return profile_radius_mm;
    };
    constexpr double captured = 0.98;
    table.kernel_radius_mm = radiusAt(captured);
    auto shareWithin = [&](int c, double radius) {
        const double x = std::clamp(radius / ring_width, 0.0, double(profile_rings));
        const int r = std::min(static_cast<int>(x), profile_rings - 1);
        double sum = 0.0;
        for (int k = 0; k < r; ++k) sum += profiles[c][k];
        return sum + (x - r) * profiles[c][r];
    };
    const double golden_angle = std::numbers::pi * (3.0 - std::sqrt(5.0));
    for (int t = 0; t < 12; ++t) {
        const double inner = radiusAt(captured * t / 12.0), outer = t == 11 ? 1e9 : radiusAt(captured * (t + 1) / 12.0);
        const double radius = radiusAt(captured * (t + 0.5) / 12.0);
        table.tap_offset_mm[t] = glm::vec2(radius * std::cos(t * golden_angle), radius * std::sin(t * golden_angle));
        for (int c = 0; c < 3; ++c)
            table.tap_weight[t][c] = static_cast<float>(shareWithin(c, std::min(outer, profile_radius_mm)) - shareWithin(c, inner));
    }
    for (int c = 0; c < 3; ++c) {
        float sum = 0.f;
        for (const glm::vec3& w : table.tap_weight) sum += w[c];
        for (glm::vec3& w : table.tap_weight) w[c] = sum > 0.f ? w[c] / sum : 1.f / 12.f;
    }
    return table;
}

namespace {
// What the table depends on, as the doubles that make up the key.
std::vector<double> tableKey(const Material& m) {
    std::vector<double> key = {9.0 /* format version */, double(LayeredTransportTable::enamel_samples),
                               double(LayeredTransportTable::dentine_samples), double(TransportTableSettings{}.paths),
                               double(TransportTableSettings{}.profile_paths)};
    for (const LayerOptics* layer : {&m.enamel, &m.dentine}) {
        key.insert(key.end(), {layer->eta, layer->g});
        for (int c = 0; c < 3; ++c) key.insert(key.end(), {layer->sigma_a[c], layer->sigma_s[c]});
    }
    key.insert(key.end(), {m.saliva ? 1.0 : 0.0, m.saliva ? m.saliva_eta : 0.0});
    return key;
}

std::uint64_t hashOf(const std::vector<double>& key) {
    std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the bytes
    for (double value : key) {
        unsigned char bytes[sizeof(double)];
        std::memcpy(bytes, &value, sizeof bytes);
        for (unsigned char b : bytes) h = (h ^ b) * 1099511628211ull;
    }
    return h;
}

std::filesystem::path cacheFolder() { return cacheDirectory("transport"); }

// The file holds the key, then every float of the table: a file of another key or size is
// ignored (a hash collision, or a table of an older layout).
template <class T>
void put(std::ostream& out, const T& value) {
    out.write(reinterpret_cast<const char*>(&value), sizeof value);
}
template <class T>
bool get(std::istream& in, T& value) {
    return static_cast<bool>(in.read(reinterpret_cast<char*>(&value), sizeof value));
}

bool readTable(const std::filesystem::path& file, const std::vector<double>& key, LayeredTransportTable& table) {
    std::ifstream in(file, std::ios::binary);
    if (!in) return false;
    for (double expected : key) {
        double value = 0.0;
        if (!get(in, value) || value != expected) return false;
    }
    constexpr int samples = LayeredTransportTable::enamel_samples * LayeredTransportTable::dentine_samples;
    constexpr int ball_samples = LayeredTransportTable::enamel_samples * LayeredTransportTable::radius_samples;
    for (auto* part : {&table.reflected_enamel, &table.reflected_dentine, &table.transmitted}) {
        part->resize(samples);
        for (glm::vec3& v : *part)
            if (!get(in, v)) return false;
    }
    for (auto& part : table.ball) {
        part.resize(ball_samples);
        for (glm::vec3& v : part)
            if (!get(in, v)) return false;
    }
    for (glm::vec2& offset : table.tap_offset_mm)
        if (!get(in, offset)) return false;
    for (glm::vec3& weight : table.tap_weight)
        if (!get(in, weight)) return false;
    if (!get(in, table.kernel_radius_mm)) return false;
    if (!get(in, table.exit_cosine)) return false;
    for (double& m : table.front_face_moments)
        if (!get(in, m)) return false;
    return get(in, table.diffuse_front_transmittance);
}

void writeTable(const std::filesystem::path& file, const std::vector<double>& key, const LayeredTransportTable& table) {
    writeCacheFile(file, [&](std::ofstream& out) {
        for (double value : key) put(out, value);
        for (const auto* part : {&table.reflected_enamel, &table.reflected_dentine, &table.transmitted})
            for (const glm::vec3& v : *part) put(out, v);
        for (const auto& part : table.ball)
            for (const glm::vec3& v : part) put(out, v);
        for (const glm::vec2& offset : table.tap_offset_mm) put(out, offset);
        for (const glm::vec3& weight : table.tap_weight) put(out, weight);
        put(out, table.kernel_radius_mm);
        put(out, table.exit_cosine);
        for (double m : table.front_face_moments) put(out, m);
        put(out, table.diffuse_front_transmittance);
    });
}
}  // namespace

namespace {
// The tables of this process, newest first, and the walk running in the background.
struct TableMemory {
    std::mutex guard;
    std::list<std::pair<std::vector<double>, LayeredTransportTable>> recent;
    std::thread walker;
    bool walking = false;
    std::optional<Material> next;  // asked for while a walk ran

    std::optional<LayeredTransportTable> find(const std::vector<double>& key) {
        for (auto it = recent.begin(); it != recent.end(); ++it)
            if (it->first == key) {
                recent.splice(recent.begin(), recent, it);
                return recent.front().second;
            }
        return std::nullopt;
    }
    void remember(const std::vector<double>& key, const LayeredTransportTable& table) {
        recent.emplace_front(key, table);
        if (recent.size() > 8) recent.pop_back();
    }
    ~TableMemory() {
        {
            std::lock_guard lock(guard);
            next.reset();
        }
        if (walker.joinable()) walker.join();
    }
};

TableMemory& memory() {
    static TableMemory instance;
    return instance;
}

std::filesystem::path cacheFileFor(const std::vector<double>& key) {
    const std::filesystem::path folder = cacheFolder();
    if (folder.empty()) return {};
    char name[32];
    std::snprintf(name, sizeof name, "%016llx.bin", static_cast<unsigned long long>(hashOf(key)));
    return folder / name;
}

// From disk, or walked (and then written to disk).
LayeredTransportTable loadOrWalk(const Material& material, const std::vector<double>& key) {
    LayeredTransportTable table;
    const std::filesystem::path file = cacheFileFor(key);
    if (file.empty() || !readTable(file, key, table)) {
        table = buildLayeredTransportTable(material);
        if (!file.empty()) writeTable(file, key, table);
    }
    return table;
}

void walkInBackground(TableMemory& m, const Material& material) {
    // Called with m.guard held.
    if (m.walker.joinable()) m.walker.join();  // finished: walking is false
    m.walking = true;
    m.walker = std::thread([&m, material] {
        Material current = material;
        for (;;) {
            const std::vector<double> key = tableKey(current);
            const LayeredTransportTable table = loadOrWalk(current, key);
            std::lock_guard lock(m.guard);
            m.remember(key, table);
            if (!m.next) {
                m.walking = false;
                return;
            }
            current = *m.next;
            m.next.reset();
        }
    });
}
}  // namespace

LayeredTransportTable layeredTransportTableFor(const Material& material) {
    TableMemory& m = memory();
    const std::vector<double> key = tableKey(material);
    {
        std::lock_guard lock(m.guard);
        if (auto found = m.find(key)) return *found;
    }
    const LayeredTransportTable table = loadOrWalk(material, key);
    std::lock_guard lock(m.guard);
    m.remember(key, table);
    return table;
}

std::optional<LayeredTransportTable> layeredTransportTableIfReady(const Material& material) {
    TableMemory& m = memory();
    const std::vector<double> key = tableKey(material);
    {
        std::lock_guard lock(m.guard);
        if (auto found = m.find(key)) return found;
    }
    LayeredTransportTable table;
    const std::filesystem::path file = cacheFileFor(key);
    std::lock_guard lock(m.guard);
    if (!file.empty() && readTable(file, key, table)) {
        m.remember(key, table);
        return table;
    }
    if (m.walking) m.next = material;
    else walkInBackground(m, material);
    return std::nullopt;
}

bool layeredTransportTableReady(const Material& material) {
    TableMemory& m = memory();
    const std::vector<double> key = tableKey(material);
    std::lock_guard lock(m.guard);
    for (const auto& entry : m.recent)
        if (entry.first == key) return true;
    const std::filesystem::path file = cacheFileFor(key);
    return !file.empty() && std::filesystem::exists(file);
}

}  // namespace opal::optics
