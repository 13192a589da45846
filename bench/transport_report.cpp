// opal-transport-report: Opal's images of the light-transport validation scenes
// (tests/transport/scenes.json) against the path tracer's (tests/transport/references), by
// CIEDE2000 over the tooth. Each scene is rendered by opal-render with the reference's camera,
// environment and optics, as scene-linear EXR; both images are averaged in blocks of 4x4 pixels
// (above the reference's noise), and every block the tooth covers whole in the reference is
// compared. White is radiance 1 (a white diffuser under a uniform environment of radiance 1).
//
//   opal-transport-report [--opal-render PATH] [--images DIR (also NAME_opal.exr)] [--only NAME]... [--max-mean DE]
//                         [--max-p95 DE] [--max-channel-error FRACTION] [--scene-bounds]
//                         [-- OPAL-RENDER ARGS...]
//
// Prints, for each scene, mean and 95th-percentile dE00 and both mean colours; exits 1 where a
// scene exceeds a bound given (--scene-bounds: each scene's own "bound" in scenes.json, which
// records what the default model reached there). Arguments after -- go to opal-render
// (--set enamel.scattering=paper).

#include "opal/colour/Cielab.h"
#include "opal/io/Image.h"

#include <glm/geometric.hpp>

#include <QCoreApplication>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

using namespace opal;

namespace {

constexpr int block = 4;

struct Comparison {
    double mean_delta_e = 0.0, p95_delta_e = 0.0;
    double median_noise = 0.0;  // the reference's standard error of a block's luminance, relative
    glm::dvec3 opal_mean{0.0}, reference_mean{0.0};
    int blocks = 0;
    // The channel of mean radiance farthest from the reference's: Opal's / the reference's - 1.
    double channelError() const {
        double worst = 0.0;
        for (int c = 0; c < 3; ++c) {
            const double error = opal_mean[c] / reference_mean[c] - 1.0;
            if (std::abs(error) > std::abs(worst)) worst = error;
        }
        return worst;
    }
};

glm::dvec3 pixel(const FloatImage& image, int x, int y) { return {image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2)}; }

// Blocks the tooth covers whole; dE00 of their means.
Comparison compare(const FloatImage& opal, const FloatImage& reference, const FloatImage& mask, const FloatImage& stderr_image,
                   FloatImage* heat) {
    Comparison result;
    std::vector<double> errors, noise;
    for (int by = 0; by + block <= reference.height; by += block)
        for (int bx = 0; bx + block <= reference.width; bx += block) {
            glm::dvec3 o(0.0), r(0.0);
            double variance = 0.0;
            bool covered = true;
            for (int y = by; y < by + block && covered; ++y)
                for (int x = bx; x < bx + block; ++x) {
                    if (mask.at(x, y, 0) < 0.999f) {
                        covered = false;
                        break;
                    }
                    o += pixel(opal, x, y);
                    r += pixel(reference, x, y);
                    const double s = glm::dot(pixel(stderr_image, x, y), glm::dvec3(0.2126, 0.7152, 0.0722));
                    variance += s * s;
                }
            if (!covered) continue;
            o /= double(block * block);
            r /= double(block * block);
            const double error = colour::deltaE2000(colour::linearRec709ToLab(o), colour::linearRec709ToLab(r));
            errors.push_back(error);
            const double luminance = glm::dot(r, glm::dvec3(0.2126, 0.7152, 0.0722));
            noise.push_back(luminance > 0.0 ? std::sqrt(variance) / double(block * block) / luminance : 0.0);
            result.opal_mean += o;
            result.reference_mean += r;
            if (heat)
                for (int y = by; y < by + block; ++y)
                    for (int x = bx; x < bx + block; ++x) {
                        // 0 black, 2 green (the bound), 5 yellow, 10 and over red.
                        const float e = static_cast<float>(error);
                        const glm::vec3 c = e < 2.f ? glm::vec3(0.f, e / 2.f, 0.f)
                                            : e < 5.f ? glm::vec3((e - 2.f) / 3.f, 1.f, 0.f)
                                                      : glm::vec3(1.f, std::max(0.f, 1.f - (e - 5.f) / 5.f), 0.f);
                        for (int ch = 0; ch < 3; ++ch) heat->pixels[(static_cast<std::size_t>(y) * heat->width + x) * 4 + ch] = c[ch];
                    }
        }
    result.blocks = static_cast<int>(errors.size());
    if (errors.empty()) return result;
    result.opal_mean /= double(errors.size());
    result.reference_mean /= double(errors.size());
    double sum = 0.0;
    for (double e : errors) sum += e;
    result.mean_delta_e = sum / errors.size();
    std::sort(errors.begin(), errors.end());
    std::sort(noise.begin(), noise.end());
    result.median_noise = noise[noise.size() / 2];
    result.p95_delta_e = errors[std::min(errors.size() - 1, static_cast<std::size_t>(0.95 * errors.size()))];
    return result;
}

float srgb(float linear) {
    const float v = std::clamp(linear, 0.f, 1.f);
    return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.f / 2.4f) - 0.055f;
}

// Opal | path tracer | dE00 per block, display-encoded (radiance 1 is white).
FloatImage sideBySide(const FloatImage& opal, const FloatImage& reference, const FloatImage& heat) {
    FloatImage out;
    out.width = 3 * reference.width;
    out.height = reference.height;
    out.pixels.assign(static_cast<std::size_t>(out.width) * out.height * 4, 1.f);
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < reference.width; ++x)
            for (int c = 0; c < 3; ++c) {
                auto put = [&](int panel, float v) { out.pixels[(static_cast<std::size_t>(y) * out.width + panel * reference.width + x) * 4 + c] = v; };
                put(0, srgb(opal.at(x, y, c)));
                put(1, srgb(reference.at(x, y, c)));
                put(2, heat.at(x, y, c));
            }
    return out;
}

std::optional<QJsonObject> readJson(const std::filesystem::path& file) {
    QFile f(QString::fromStdString(file.string()));
    if (!f.open(QIODevice::ReadOnly)) return std::nullopt;
    const QJsonDocument document = QJsonDocument::fromJson(f.readAll());
    if (!document.isObject()) return std::nullopt;
    return document.object();
}

QString triple(const QJsonArray& v) { return QString("%1,%2,%3").arg(v[0].toDouble(), 0, 'g', 10).arg(v[1].toDouble(), 0, 'g', 10).arg(v[2].toDouble(), 0, 'g', 10); }

}  // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    std::filesystem::path root = OPAL_BENCH_SOURCE_DIR;
    std::string opal_render = (std::filesystem::path(argv[0]).parent_path() / "opal-render").string();
    std::optional<std::filesystem::path> images;
    std::vector<std::string> only;
    double max_mean = 1e9, max_p95 = 1e9, max_channel = 1e9;
    bool scene_bounds = false;
    QStringList passthrough;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) {
                std::cerr << "opal-transport-report: " << a << " needs a value\n";
                std::exit(2);
            }
            return argv[++i];
        };
        if (a == "--opal-render") opal_render = value();
        else if (a == "--images") images = value();
        else if (a == "--only") only.push_back(value());
        else if (a == "--max-mean") max_mean = std::stod(value());
        else if (a == "--max-p95") max_p95 = std::stod(value());
        else if (a == "--max-channel-error") max_channel = std::stod(value());
        else if (a == "--source") root = value();
        else if (a == "--scene-bounds") scene_bounds = true;
        else if (a == "--") {
            for (++i; i < argc; ++i) passthrough << QString::fromLocal8Bit(argv[i]);
        } else {
            std::cerr << "opal-transport-report: unknown option " << a << "\n";
            return 2;
        }
    }
    const std::filesystem::path manifest_file = root / "tests" / "transport" / "scenes.json";
    const auto manifest = readJson(manifest_file);
    if (!manifest) {
        std::cerr << "opal-transport-report: " << manifest_file << ": cannot read the scenes\n";
        return 2;
    }
    if (images) std::filesystem::create_directories(*images);
    QTemporaryDir scratch;
    const int size = (*manifest)["size"].toInt();
    const QJsonObject defaults = (*manifest)["optics"].toObject();
    std::printf("%-28s %7s %7s %6s %6s   %-20s %-20s %s\n", "scene", "mean", "p95", "blocks", "noise", "Opal RGB", "path tracer RGB",
                "worst channel");
    bool failed = false;
    int compared = 0;
    for (const QJsonValue& value : (*manifest)["scenes"].toArray()) {
        const QJsonObject scene = value.toObject();
        const std::string name = scene["name"].toString().toStdString();
        if (!only.empty() && std::find(only.begin(), only.end(), name) == only.end()) continue;
        const std::filesystem::path reference_prefix = root / "tests" / "transport" / "references" / name;
        const auto info = readJson(reference_prefix.string() + ".json");
        if (!info) {
            std::printf("%-28s (no reference)\n", name.c_str());
            continue;
        }
        const std::filesystem::path scan = std::filesystem::weakly_canonical(root / scene["scan"].toString().toStdString());
        if (!std::filesystem::exists(scan)) {
            std::printf("%-28s (scan %s not here)\n", name.c_str(), scan.string().c_str());
            continue;
        }
        const QJsonObject camera = (*info)["opal_camera"].toObject();
        const QString env = scene["env"].toString() == "sky" ? QString::fromStdString((root / "tests" / "transport" / "sky.exr").string())
                                                             : QString::fromStdString((root / scene["env"].toString().toStdString()).string());
        const QString output = scratch.filePath(QString::fromStdString(name) + ".exr");
        QStringList args = {QString::fromStdString(scan.string()), "--size", QString("%1x%1").arg(size), "--env", env,
                            "--env-rotate", QString::number(scene["env_rotate"].toDouble()), "--eye", triple(camera["eye"].toArray()),
                            "--target", triple(camera["target"].toArray()), "--up", triple(camera["up"].toArray()), "--fov",
                            QString::number(camera["fov"].toDouble(), 'g', 10), "--set", "saliva=off"};
        QJsonObject optics = defaults;
        const QJsonObject own_optics = scene["optics"].toObject();
        for (auto it = own_optics.begin(); it != own_optics.end(); ++it) optics[it.key()] = it.value();
        for (auto it = optics.begin(); it != optics.end(); ++it) args << "--set" << it.key() + "=" + it.value().toString();
        args << passthrough << "-o" << output;
        QProcess render;
        render.setProcessChannelMode(QProcess::MergedChannels);
        render.start(QString::fromStdString(opal_render), args);
        if (!render.waitForFinished(600000) || render.exitCode() != 0) {
            std::cerr << "opal-transport-report: opal-render failed on " << name << ":\n" << render.readAll().toStdString();
            return 2;
        }
        auto opal = readImage(output.toStdString());
        auto reference = readImage(reference_prefix.string() + ".exr");
        auto mask = readImage(reference_prefix.string() + "_mask.exr");
        auto noise = readImage(reference_prefix.string() + "_stderr.exr");
        if (!opal || !reference || !mask || !noise) {
            std::cerr << "opal-transport-report: " << name << ": "
                      << (!opal ? opal.error() : !reference ? reference.error() : !mask ? mask.error() : noise.error()) << "\n";
            return 2;
        }
        if (opal->width != reference->width || opal->height != reference->height) {
            std::cerr << "opal-transport-report: " << name << ": Opal's image and the reference differ in size\n";
            return 2;
        }
        FloatImage heat = *reference;
        heat.channels = 4;
        heat.pixels.assign(static_cast<std::size_t>(heat.width) * heat.height * 4, 0.f);
        for (std::size_t i = 3; i < heat.pixels.size(); i += 4) heat.pixels[i] = 1.f;
        const Comparison c = compare(*opal, *reference, *mask, *noise, &heat);
        ++compared;
        double mean_bound = max_mean, p95_bound = max_p95, channel_bound = max_channel;
        if (scene_bounds && scene["bound"].isObject()) {
            const QJsonObject bound = scene["bound"].toObject();
            mean_bound = std::min(mean_bound, bound["mean"].toDouble(1e9));
            p95_bound = std::min(p95_bound, bound["p95"].toDouble(1e9));
            channel_bound = std::min(channel_bound, bound["channel"].toDouble(1e9));
        }
        const bool over = c.mean_delta_e > mean_bound || c.p95_delta_e > p95_bound || std::abs(c.channelError()) > channel_bound;
        failed = failed || over;
        std::printf("%-28s %7.2f %7.2f %6d %5.1f%%   %.3f/%.3f/%.3f    %.3f/%.3f/%.3f    %+.1f%%%s\n", name.c_str(), c.mean_delta_e,
                    c.p95_delta_e, c.blocks, 100.0 * c.median_noise, c.opal_mean.r, c.opal_mean.g, c.opal_mean.b, c.reference_mean.r, c.reference_mean.g,
                    c.reference_mean.b, 100.0 * c.channelError(), over ? "   OVER THE BOUND" : "");
        if (images) {
            // Opal's own scene-linear image beside the picture, for closer study of the residual.
            std::filesystem::copy_file(output.toStdString(), *images / (name + "_opal.exr"),
                                       std::filesystem::copy_options::overwrite_existing);
            const Status written = writeImage(*images / (name + ".png"), sideBySide(*opal, *reference, heat));
            if (!written) std::cerr << "opal-transport-report: " << written.error() << "\n";
        }
    }
    if (compared == 0) {
        std::cerr << "opal-transport-report: no scene compared\n";
        return 2;
    }
    return failed ? 1 : 0;
}
