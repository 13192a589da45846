#include "FrameStats.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>

#include <algorithm>

namespace opal::render_cli {

Summary summarise(std::vector<double> samples) {
    if (samples.empty()) return {};
    std::sort(samples.begin(), samples.end());
    const std::size_t n = samples.size();
    const double median = n % 2 ? samples[n / 2] : 0.5 * (samples[n / 2 - 1] + samples[n / 2]);
    return {samples.front(), median, samples.back()};
}

namespace {
QJsonObject toJson(const Summary& s) {
    return QJsonObject{{"min_ms", s.min_ms}, {"median_ms", s.median_ms}, {"max_ms", s.max_ms}};
}
}  // namespace

Status writeStatsJson(const std::filesystem::path& file, const RunStats& stats) {
    QJsonObject root;
    root["gl_renderer"] = QString::fromStdString(stats.gl_renderer);
    root["teeth"] = static_cast<qint64>(stats.teeth);
    root["triangles"] = static_cast<qint64>(stats.triangles);
    root["width"] = stats.width;
    root["height"] = stats.height;
    root["frames"] = static_cast<qint64>(stats.frame_gpu_ms.size());
    QJsonObject setup;
    for (const auto& [name, ms] : stats.setup_ms) setup[QString::fromStdString(name)] = ms;
    root["setup_ms"] = setup;
    QJsonArray passes;
    for (const std::string& name : stats.pass_order) {
        QJsonObject pass = toJson(summarise(stats.pass_gpu_ms.at(name)));
        pass["pass"] = QString::fromStdString(name);
        passes.append(pass);
    }
    root["passes_gpu"] = passes;
    root["frame_gpu"] = toJson(summarise(stats.frame_gpu_ms));
    root["frame_wall"] = toJson(summarise(stats.frame_wall_ms));

    QSaveFile out(QString::fromStdString(file.string()));
    if (!out.open(QIODevice::WriteOnly)) return makeError(file.string() + ": " + out.errorString().toStdString());
    out.write(QJsonDocument(root).toJson(QJsonDocument::Indented));
    if (!out.commit()) return makeError(file.string() + ": " + out.errorString().toStdString());
    return Status::success();
}

}  // namespace opal::render_cli
