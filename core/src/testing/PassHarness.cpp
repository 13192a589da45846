#include "opal/testing/PassHarness.h"

#include "opal/app/SceneLoading.h"
#include "opal/render/OffscreenContext.h"
#include "opal/render/PipelineFactory.h"
#include "opal/util/Paths.h"

#include <QGuiApplication>

#ifdef _WIN32
#include <windows.h>
#else
#include <dlfcn.h>
#endif


namespace opal::sdk {

namespace {
// The tree the Opal core library was loaded from: the build tree, an installed prefix or an
// unpacked tarball all have lib/opal/plugins and share/opal above the library (lib/ on Linux,
// bin/ on Windows). A plugin's test does not run from Opal's bin/, so this, and not the
// executable's folder, is where the host's plugins are.
std::filesystem::path coreLibraryTree() {
    std::filesystem::path library;
#ifdef _WIN32
    HMODULE module = nullptr;
    if (GetModuleHandleExW(GET_MODULE_HANDLE_EX_FLAG_FROM_ADDRESS | GET_MODULE_HANDLE_EX_FLAG_UNCHANGED_REFCOUNT,
                           reinterpret_cast<LPCWSTR>(&dataDirectory), &module)) {
        std::wstring path(32768, L'\0');
        const DWORD length = GetModuleFileNameW(module, path.data(), static_cast<DWORD>(path.size()));
        library = path.substr(0, length);
    }
#else
    Dl_info info{};
    if (dladdr(reinterpret_cast<void*>(&dataDirectory), &info) && info.dli_fname) library = info.dli_fname;
#endif
    std::error_code error;
    library = std::filesystem::weakly_canonical(library, error);
    for (auto dir = library.parent_path(); !dir.empty() && dir != dir.root_path(); dir = dir.parent_path())
        if (std::filesystem::is_directory(dir / "share" / "opal", error)) return dir;
    return executableDirectory().parent_path();
}
}  // namespace

std::filesystem::path hostPluginDirectory() { return coreLibraryTree() / "lib" / "opal" / "plugins"; }
std::filesystem::path hostDataDirectory() { return coreLibraryTree() / "share" / "opal"; }

namespace {
// QGuiApplication keeps references to argc and argv for its whole life.
int application_argc = 1;
char application_name[] = "opal-pass-harness";
char* application_argv[] = {application_name, nullptr};

void ensureApplication() {
    if (QGuiApplication::instance()) return;
    setDefaultSurfaceFormat();
    new QGuiApplication(application_argc, application_argv);  // lives until the test ends
}
}  // namespace

Result<std::unique_ptr<PassHarness>> PassHarness::create(const HarnessOptions& options) {
    // The bundled files and the plugins' data are found through OPAL_DATA_DIR, since a plugin's
    // test does not run from Opal's bin/.
    if (!qEnvironmentVariableIsSet("OPAL_DATA_DIR"))
        qputenv("OPAL_DATA_DIR", QByteArray::fromStdString(hostDataDirectory().string()));
    ensureApplication();
    std::unique_ptr<PassHarness> harness(new PassHarness);
    harness->options_ = options;
    auto context = OffscreenContext::create();
    if (!context) return makeError(context.error());
    harness->context_ = std::move(context).value();

    PluginRegistry& plugins = harness->plugins_;
    if (options.load_host_plugins) plugins.discover({hostPluginDirectory()});
    for (const auto& file : options.plugin_files) {
        const PluginRecord& record = plugins.loadFile(file);
        if (record.state != PluginState::Loaded)
            return makeError(file.string() + ": " + std::string(toString(record.state)) + ": " + record.message);
    }

    const auto scan = options.scan.empty() ? bundledSampleScan() : options.scan;
    auto imported = importScans(plugins, {scan}, harness->scene_.teeth);
    if (!imported) return makeError(imported.error());
    if (const Status dentine = buildDentine(plugins, harness->scene_.teeth, options.dentine_method); !dentine)
        return makeError(dentine.error());
    auto environment = loadEnvironment(plugins, options.environment.empty() ? bundledEnvironment() : options.environment);
    if (!environment) return makeError(environment.error());
    harness->scene_.environment = std::move(environment).value();
    applyStandardView(harness->scene_, options.view, static_cast<double>(options.width) / options.height,
                      harness->scene_.camera);
    return harness;
}

PassHarness::~PassHarness() = default;

Result<FloatImage> PassHarness::render(const std::string& texture, const FrameSettings& settings) {
    return renderFrame({}, texture, settings);
}

Result<FloatImage> PassHarness::renderWithout(const std::string& plugin_id, const std::string& texture,
                                              const FrameSettings& settings) {
    return renderFrame(plugin_id, texture, settings);
}

Result<FloatImage> PassHarness::renderFrame(const std::string& skipped_plugin, const std::string& texture,
                                            const FrameSettings& settings) {
    PipelineChoice choice;
    if (!skipped_plugin.empty()) choice.left_out_plugins.push_back(skipped_plugin);
    auto renderer = createRenderer(context_->gl(), plugins_, choice);
    if (!renderer) return makeError(renderer.error());
    graph_ = (*renderer)->describeGraph();
    auto timing = (*renderer)->render(scene_, options_.width, options_.height, settings);
    auto image = timing ? (*renderer)->read(texture) : Result<FloatImage>(makeError(timing.error()));
    (*renderer)->release();
    return image;
}

}  // namespace opal::sdk
