// The plugin host against plugins that are broken in every way it distinguishes: each is
// reported with its own state and a reason naming the file, and the others still load.

#include "TestPaths.h"

#include "opal/plugin/DentineBuilder.h"
#include "opal/plugin/PluginRegistry.h"
#include "opal/plugin/ScanImporter.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

using namespace opal;
using namespace opal::test;

namespace {
const PluginRecord& recordFor(const PluginRegistry& registry, const std::string& file_stem) {
    for (const PluginRecord& record : registry.records())
        if (record.file.stem() == file_stem) return record;
    throw std::runtime_error("no record for " + file_stem);
}
}  // namespace

class PluginHostTest : public ::testing::Test {
protected:
    void SetUp() override { registry_.discover({pluginDir(), testPluginDir()}); }
    PluginRegistry registry_;
};

TEST_F(PluginHostTest, LoadsTheBundledPluginsOfEveryKind) {
    std::map<PluginKind, int> loaded;
    for (const PluginRecord& record : registry_.records())
        if (record.state == PluginState::Loaded && record.file.parent_path() == pluginDir()) ++loaded[*record.kind];
    EXPECT_EQ(loaded[PluginKind::ScanImporter], 1);
    EXPECT_EQ(loaded[PluginKind::RenderPass], 2);
    EXPECT_EQ(loaded[PluginKind::Environment], 1);
    EXPECT_EQ(loaded[PluginKind::DisplayTransform], 2);
    EXPECT_EQ(loaded[PluginKind::DentineBuilder], 2);
    std::set<std::string> methods;
    for (const DentineBuilder* builder : registry_.dentineBuilders()) methods.insert(builder->method());
    EXPECT_EQ(methods, (std::set<std::string>{"robust", "scaling"}));
    const PluginRecord& importer = recordFor(registry_, "opal-importer-openmesh");
    EXPECT_EQ(importer.id, "org.opal.importer.openmesh");
    EXPECT_EQ(importer.api, "1.0");
    EXPECT_EQ(registry_.idOf(registry_.scanImporters().front()), "org.opal.importer.openmesh");
}

TEST_F(PluginHostTest, GivesEachFailureItsOwnStateAndReason) {
    const struct {
        const char* file;
        PluginState state;
        const char* reason;
    } expected[] = {
        {"not_a_plugin", PluginState::NotAPlugin, "the file is not a Qt plugin library"},
        {"no_metadata", PluginState::MissingMetadata, "the Qt plugin has no Opal metadata"},
        {"missing_id", PluginState::InvalidMetadata, "the metadata field \"id\" is missing or not a non-empty string"},
        {"wrong_api_major", PluginState::WrongApiVersion,
         "built for scan-importer API 2.0, this Opal provides 1.0 (a different major version)"},
        {"newer_api_minor", PluginState::WrongApiVersion,
         "built for scan-importer API 1.7, this Opal provides 1.0 (a newer minor version: update Opal to load it)"},
        {"unknown_kind", PluginState::UnknownKind, "the kind \"shader\" is not one of"},
        {"init_throws", PluginState::InitialisationFailed, "initialisation threw: the licence dongle is missing"},
        {"init_fails", PluginState::InitialisationFailed, "no calibration file"},
        {"wrong_interface", PluginState::WrongInterface, "its object does not implement the display-transform interface"},
    };
    for (const auto& e : expected) {
        SCOPED_TRACE(e.file);
        const PluginRecord& record = recordFor(registry_, e.file);
        EXPECT_EQ(record.state, e.state) << toString(record.state) << ": " << record.message;
        EXPECT_EQ(record.message.rfind(e.reason, 0), 0u) << record.message;
        EXPECT_EQ(record.instance, nullptr);
    }
    // The report names the file and the reason of each failure.
    const std::string report = registry_.report();
    EXPECT_NE(report.find((testPluginDir() / "init_throws.so").string()), std::string::npos);
    EXPECT_NE(report.find("initialisation failed: initialisation threw: the licence dongle is missing"), std::string::npos);
}

TEST_F(PluginHostTest, TheSecondPluginWithAnIdIsRefusedAndTheFirstStays) {
    // Files load in name order: duplicate_id.so comes before good_fixture.so.
    const PluginRecord& first = recordFor(registry_, "duplicate_id");
    const PluginRecord& second = recordFor(registry_, "good_fixture");
    EXPECT_EQ(first.state, PluginState::Loaded);
    EXPECT_EQ(second.state, PluginState::DuplicateId);
    EXPECT_EQ(second.message, "the id org.opal.test.good is already loaded from " + first.file.string());
}

TEST_F(PluginHostTest, FailuresDoNotStopTheRest) {
    EXPECT_EQ(registry_.failureCount(), 10u);
    // The real importer is still chosen for a real scan.
    auto importer = registry_.importerFor(sampleMolar());
    ASSERT_TRUE(importer) << importer.error();
    EXPECT_EQ(registry_.idOf(*importer), "org.opal.importer.openmesh");
    auto scan = (*importer)->import(sampleMolar());
    EXPECT_TRUE(scan) << scan.error();
}

TEST(PluginSearchPath, SkipsMissingDirectories) {
    PluginRegistry registry;
    registry.discover({"/nonexistent/opal/plugins"});
    EXPECT_TRUE(registry.records().empty());
}
