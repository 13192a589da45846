#pragma once
// Finds, checks and loads Opal's plugins. Each plugin is a Qt plugin library whose embedded JSON
// metadata (the plugin.json sidecar next to its sources) says what it is:
//   { "id": "org.opal.importer.openmesh", "name": "...", "version": "1.0.0",
//     "api": "1.0", "kind": "scan-importer" }
// The metadata is read without running the plugin's code. Every way a file can fail to become a
// plugin is its own state with a message naming the file; failures are logged and skipped.

#include "opal/plugin/PluginInterface.h"
#include "opal/plugin/PluginKind.h"
#include "opal/scene/EffectSettings.h"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

class QObject;
class QPluginLoader;

namespace opal {

class ScanImporter;
class DentineBuilder;
class RenderPassPlugin;
class EnvironmentLoader;
class DisplayTransform;

enum class PluginState {
    Loaded = 1,
    NotAPlugin,            // not a Qt plugin library (no plugin metadata in it)
    MissingMetadata,       // a Qt plugin without Opal's metadata
    InvalidMetadata,       // a field missing or of the wrong type
    UnknownKind,
    WrongApiVersion,       // built for an API this host does not speak
    DuplicateId,           // another plugin with this id was loaded first
    LoadFailed,            // the library or its instance could not be loaded
    WrongInterface,        // the instance does not implement its declared kind
    InitialisationFailed,
};

std::string_view toString(PluginState state);

struct PluginRecord {
    std::filesystem::path file;
    std::string id;
    std::string name;
    std::string version;
    std::string api;
    std::optional<PluginKind> kind;
    PluginState state = PluginState::NotAPlugin;
    std::string message;  // why it failed; empty when loaded
    QObject* instance = nullptr;
};

class PluginRegistry {
public:
    PluginRegistry();
    ~PluginRegistry();
    PluginRegistry(const PluginRegistry&) = delete;
    PluginRegistry& operator=(const PluginRegistry&) = delete;

    // Loads every library file in the directories, in order; a directory that does not exist is
    // skipped. Files are taken in name order, so that which of two equal ids wins is stable.
    void discover(const std::vector<std::filesystem::path>& directories);
    const PluginRecord& loadFile(const std::filesystem::path& file);

    const std::vector<PluginRecord>& records() const { return records_; }
    std::size_t failureCount() const;
    // A table for --list-plugins: one line per file, loaded ones first.
    std::string report() const;

    std::vector<const ScanImporter*> scanImporters() const;
    std::vector<const DentineBuilder*> dentineBuilders() const;
    std::vector<const RenderPassPlugin*> renderPasses() const;
    std::vector<const EnvironmentLoader*> environmentLoaders() const;
    std::vector<const DisplayTransform*> displayTransforms() const;

    // Every parameter the loaded render-pass plugins offer.
    std::vector<EffectParameter> effectParameters() const;

    // The first importer or loader that takes the file's extension, or an error listing the
    // extensions that are supported.
    Result<const ScanImporter*> importerFor(const std::filesystem::path& file) const;
    Result<const EnvironmentLoader*> environmentLoaderFor(const std::filesystem::path& file) const;
    // The id of the plugin that provides an instance (for stats and messages).
    std::string idOf(const void* interface_pointer) const;

private:
    template <typename Interface>
    std::vector<const Interface*> loaded(PluginKind kind) const;

    std::vector<PluginRecord> records_;
    std::vector<std::unique_ptr<QPluginLoader>> loaders_;
};

}  // namespace opal
