#include "opal/plugin/PluginRegistry.h"

#include "opal/io/FileChecks.h"
#include "opal/plugin/DentineBuilder.h"
#include "opal/plugin/DisplayTransform.h"
#include "opal/plugin/EnvironmentLoader.h"
#include "opal/plugin/RenderPassPlugin.h"
#include "opal/plugin/ScanImporter.h"
#include "opal/util/Paths.h"

#include <QJsonObject>
#include <QLibrary>
#include <QLoggingCategory>
#include <QPluginLoader>

#include <algorithm>
#include <sstream>

// Loads are logged at info level (QT_LOGGING_RULES="opal.plugins.info=true"), failures always.
Q_LOGGING_CATEGORY(lcPlugins, "opal.plugins", QtWarningMsg)

namespace opal {

std::string_view toString(PluginState state) {
    switch (state) {
        case PluginState::Loaded: return "loaded";
        case PluginState::NotAPlugin: return "not a plugin";
        case PluginState::MissingMetadata: return "missing metadata";
        case PluginState::InvalidMetadata: return "invalid metadata";
        case PluginState::UnknownKind: return "unknown kind";
        case PluginState::WrongApiVersion: return "wrong API version";
        case PluginState::DuplicateId: return "duplicate id";
        case PluginState::LoadFailed: return "load failed";
        case PluginState::WrongInterface: return "wrong interface";
        case PluginState::InitialisationFailed: return "initialisation failed";
    }
    return "?";
}

PluginRegistry::PluginRegistry() = default;

// Destroying a QPluginLoader does not unload its library: the plugins stay loaded until the
// process ends, because objects they made (render passes, with their vtables) may outlive the
// registry.
PluginRegistry::~PluginRegistry() = default;

void PluginRegistry::discover(const std::vector<std::filesystem::path>& directories) {
    for (const auto& directory : directories) {
        std::error_code error;
        if (!std::filesystem::is_directory(directory, error)) continue;
        std::vector<std::filesystem::path> files;
        for (const auto& entry : std::filesystem::directory_iterator(directory, error))
            if (entry.is_regular_file(error) && QLibrary::isLibrary(QString::fromStdString(entry.path().string())))
                files.push_back(entry.path());
        std::sort(files.begin(), files.end());
        for (const auto& file : files) loadFile(file);
    }
}

namespace {

PluginInterface* asInterface(QObject* instance, PluginKind kind) {
    switch (kind) {
        case PluginKind::ScanImporter: return qobject_cast<ScanImporter*>(instance);
        case PluginKind::DentineBuilder: return qobject_cast<DentineBuilder*>(instance);
        case PluginKind::RenderPass: return qobject_cast<RenderPassPlugin*>(instance);
        case PluginKind::Environment: return qobject_cast<EnvironmentLoader*>(instance);
        case PluginKind::DisplayTransform: return qobject_cast<DisplayTransform*>(instance);
    }
    return nullptr;
}

std::string text(const QJsonObject& object, const char* key) {
    return object.value(QLatin1String(key)).toString().toStdString();
}

}  // namespace

const PluginRecord& PluginRegistry::loadFile(const std::filesystem::path& file) {
    PluginRecord record;
    record.file = file;
    auto finish = [&](PluginState state, std::string message) -> const PluginRecord& {
        record.state = state;
        record.message = std::move(message);
        if (state == PluginState::Loaded)
            qCInfo(lcPlugins, "loaded %s (%s) from %s", record.id.c_str(), record.version.c_str(), file.c_str());
        else
            qCWarning(lcPlugins, "skipped %s: %s: %s", file.c_str(), std::string(toString(state)).c_str(),
                      record.message.c_str());
        records_.push_back(std::move(record));
        return records_.back();
    };

    // An absolute name: QPluginLoader looks a relative one up in Qt's library paths instead.
    std::error_code absolute_error;
    const auto absolute = std::filesystem::absolute(file, absolute_error);
    auto loader = std::make_unique<QPluginLoader>(QString::fromStdString(absolute.string()));
    const QJsonObject qt_metadata = loader->metaData();
    if (qt_metadata.isEmpty()) return finish(PluginState::NotAPlugin, "the file is not a Qt plugin library");
    const QJsonObject metadata = qt_metadata.value(QLatin1String("MetaData")).toObject();
    if (metadata.isEmpty())
        return finish(PluginState::MissingMetadata, "the Qt plugin has no Opal metadata (Q_PLUGIN_METADATA FILE \"plugin.json\")");

    for (const char* key : {"id", "name", "version", "api", "kind"}) {
        const QJsonValue value = metadata.value(QLatin1String(key));
        if (!value.isString() || value.toString().isEmpty())
            return finish(PluginState::InvalidMetadata,
                          std::string("the metadata field \"") + key + "\" is missing or not a non-empty string");
    }
    record.id = text(metadata, "id");
    record.name = text(metadata, "name");
    record.version = text(metadata, "version");
    record.api = text(metadata, "api");
    const auto kind = pluginKindFromString(text(metadata, "kind"));
    if (!kind)
        return finish(PluginState::UnknownKind, "the kind \"" + text(metadata, "kind") +
                                                    "\" is not one of scan-importer, dentine-builder, render-pass, "
                                                    "environment, display-transform");
    record.kind = kind;
    const auto api = ApiVersion::parse(record.api);
    if (!api) return finish(PluginState::InvalidMetadata, "the api \"" + record.api + "\" is not MAJOR.MINOR");
    const ApiVersion host = hostApiVersion(*kind);
    if (!isCompatible(host, *api)) {
        const std::string why = api->major != host.major ? "a different major version"
                                                         : "a newer minor version: update Opal to load it";
        return finish(PluginState::WrongApiVersion, "built for " + std::string(toString(*kind)) + " API " +
                                                        record.api + ", this Opal provides " + host.toString() +
                                                        " (" + why + ")");
    }
    for (const PluginRecord& other : records_)
        if (other.state == PluginState::Loaded && other.id == record.id)
            return finish(PluginState::DuplicateId, "the id " + record.id + " is already loaded from " + other.file.string());

    QObject* instance = loader->instance();
    if (!instance) return finish(PluginState::LoadFailed, loader->errorString().toStdString());
    if (!asInterface(instance, *kind))
        return finish(PluginState::WrongInterface, "its object does not implement the " + std::string(toString(*kind)) +
                                                       " interface " + "(IID " +
                                                       text(qt_metadata, "IID") + ")");
    PluginContext context{file, dataDirectory()};
    const Status initialised = asInterface(instance, *kind)->initialise(context);
    if (!initialised) return finish(PluginState::InitialisationFailed, initialised.error());

    record.instance = instance;
    loaders_.push_back(std::move(loader));
    return finish(PluginState::Loaded, {});
}

std::size_t PluginRegistry::failureCount() const {
    return static_cast<std::size_t>(std::count_if(records_.begin(), records_.end(),
                                                  [](const auto& r) { return r.state != PluginState::Loaded; }));
}

std::string PluginRegistry::report() const {
    std::ostringstream out;
    for (const bool loaded : {true, false}) {
        for (const PluginRecord& record : records_) {
            if ((record.state == PluginState::Loaded) != loaded) continue;
            out << (loaded ? "loaded  " : "FAILED  ");
            if (record.kind) out << toString(*record.kind) << "  ";
            if (!record.id.empty()) out << record.id << " " << record.version << " (api " << record.api << ")  ";
            out << record.file.string();
            if (!loaded) out << "\n        " << toString(record.state) << ": " << record.message;
            out << "\n";
        }
    }
    return out.str();
}

template <typename Interface>
std::vector<const Interface*> PluginRegistry::loaded(PluginKind kind) const {
    std::vector<const Interface*> result;
    for (const PluginRecord& record : records_)
        if (record.state == PluginState::Loaded && record.kind == kind)
            if (auto* typed = qobject_cast<Interface*>(record.instance)) result.push_back(typed);
    return result;
}

std::vector<const ScanImporter*> PluginRegistry::scanImporters() const { return loaded<ScanImporter>(PluginKind::ScanImporter); }
std::vector<const DentineBuilder*> PluginRegistry::dentineBuilders() const { return loaded<DentineBuilder>(PluginKind::DentineBuilder); }
std::vector<const RenderPassPlugin*> PluginRegistry::renderPasses() const { return loaded<RenderPassPlugin>(PluginKind::RenderPass); }
std::vector<const EnvironmentLoader*> PluginRegistry::environmentLoaders() const { return loaded<EnvironmentLoader>(PluginKind::Environment); }
std::vector<const DisplayTransform*> PluginRegistry::displayTransforms() const { return loaded<DisplayTransform>(PluginKind::DisplayTransform); }

std::vector<EffectParameter> PluginRegistry::effectParameters() const {
    std::vector<EffectParameter> all;
    for (const RenderPassPlugin* plugin : renderPasses())
        for (EffectParameter& parameter : plugin->parameters()) all.push_back(std::move(parameter));
    return all;
}

namespace {
template <typename Plugin, typename Accepts>
Result<const Plugin*> firstAccepting(const std::vector<const Plugin*>& plugins, const std::filesystem::path& file,
                                     Accepts accepts, const char* what) {
    std::string supported;
    for (const Plugin* plugin : plugins) {
        if (accepts(*plugin)) return plugin;
        for (const auto& extension : plugin->extensions()) supported += (supported.empty() ? "." : ", .") + extension;
    }
    return makeError(displayName(file) + ": no " + what + " plugin reads '." + lowerExtension(file) + "' files" +
                     (supported.empty() ? std::string(" (no such plugin is loaded)") : " (supported: " + supported + ")"));
}
}  // namespace

Result<const ScanImporter*> PluginRegistry::importerFor(const std::filesystem::path& file) const {
    return firstAccepting(scanImporters(), file, [&](const ScanImporter& p) { return p.canImport(file); }, "scan importer");
}

Result<const EnvironmentLoader*> PluginRegistry::environmentLoaderFor(const std::filesystem::path& file) const {
    return firstAccepting(environmentLoaders(), file, [&](const EnvironmentLoader& p) { return p.canLoad(file); }, "environment");
}

std::string PluginRegistry::idOf(const void* interface_pointer) const {
    for (const PluginRecord& record : records_) {
        if (record.state != PluginState::Loaded || !record.kind) continue;
        if (static_cast<const void*>(asInterface(record.instance, *record.kind)) == interface_pointer) return record.id;
    }
    return {};
}

}  // namespace opal
