// The scan importer plugin, loaded through the plugin host as the application loads it, on
// files written in every format and on broken files made from real ones.

#include "FileBytes.h"
#include "TestPaths.h"

#include "opal/app/SceneLoading.h"
#include "opal/layers/EnamelThickness.h"
#include "opal/mesh/MeshGeometry.h"
#include "opal/plugin/PluginRegistry.h"
#include "opal/plugin/ScanImporter.h"
#include "opal/scene/ToothShape.h"

#include <OpenMesh/Core/IO/MeshIO.hh>

#include <gtest/gtest.h>

#include <cstring>
#include <cstdlib>
#include <sys/wait.h>
#include <unistd.h>
#include <fstream>
#include <random>
#include <set>

using namespace opal;
using namespace opal::test;

namespace {

class ImporterTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        registry_ = new PluginRegistry;
        registry_->loadFile(pluginDir() / "opal-importer-openmesh.so");
        ASSERT_EQ(registry_->scanImporters().size(), 1u) << registry_->report();
    }
    static void TearDownTestSuite() { delete registry_; }

    const ScanImporter& importer() const { return *registry_->scanImporters().front(); }
    Result<ImportedScan> import(const std::filesystem::path& file) const { return importer().import(file); }

    std::filesystem::path dir_ = scratchDir(::testing::UnitTest::GetInstance()->current_test_info()->name());
    static PluginRegistry* registry_;
};
PluginRegistry* ImporterTest::registry_ = nullptr;


// The bundled molar in another format, written by OpenMesh's own writers.
std::filesystem::path writeMolarAs(const ImportedScan& molar, const std::filesystem::path& file,
                                   OpenMesh::IO::Options options) {
    EXPECT_TRUE(OpenMesh::IO::write_mesh(molar.scan.components.front(), file.string(), options)) << file;
    return file;
}

}  // namespace

TEST_F(ImporterTest, ReadsTheBundledMolarAsOneClosedTooth) {
    auto scan = import(sampleMolar());
    ASSERT_TRUE(scan) << scan.error();
    EXPECT_EQ(scan->format, "PLY (ascii)");
    ASSERT_EQ(scan->scan.components.size(), 1u);
    const ToothMesh& mesh = scan->scan.components.front();
    EXPECT_EQ(mesh.n_faces(), 14296u);
    EXPECT_EQ(mesh.n_vertices(), 7150u);
    const Aabb box = boundingBox(mesh);
    // SOURCES.md: 12.1 x 19.7 x 13.0 mm, sitting near (-1, -29, -542).
    EXPECT_NEAR(box.extent().x, 12.1, 0.1);
    EXPECT_NEAR(box.extent().y, 19.7, 0.1);
    EXPECT_NEAR(box.extent().z, 13.0, 0.1);
    EXPECT_NEAR(box.centre().z, -542.0, 2.0);
    for (const auto v : mesh.vertices()) ASSERT_NEAR(mesh.normal(v).norm(), 1.0f, 1e-4f);
}

TEST_F(ImporterTest, ReadsEveryFormatToTheSameTooth) {
    auto molar = import(sampleMolar());
    ASSERT_TRUE(molar) << molar.error();
    using O = OpenMesh::IO::Options;
    const struct {
        const char* name;
        O options;
        const char* format;
    } cases[] = {{"molar_binary.stl", O(O::Binary), "STL (binary)"},
                 {"molar_ascii.stl", O(O::Default), "STL (ascii)"},
                 {"molar_binary.ply", O(O::Binary), "PLY (binary)"},
                 {"molar.obj", O(O::Default), "OBJ"},
                 {"molar.off", O(O::Default), "OFF (ascii)"}};
    for (const auto& c : cases) {
        SCOPED_TRACE(c.name);
        const auto file = writeMolarAs(*molar, dir_ / c.name, c.options);
        auto scan = import(file);
        ASSERT_TRUE(scan) << scan.error();
        EXPECT_EQ(scan->format, c.format);
        ASSERT_EQ(scan->scan.components.size(), 1u);
        EXPECT_EQ(scan->scan.components[0].n_faces(), 14296u);
        EXPECT_EQ(scan->scan.components[0].n_vertices(), 7150u);
    }
}

TEST_F(ImporterTest, KeepsPerVertexColoursOfABinaryPly) {
    auto molar = import(sampleMolar());
    ASSERT_TRUE(molar) << molar.error();
    ToothMesh coloured = molar->scan.components.front();
    for (const auto v : coloured.vertices())
        coloured.set_color(v, OpenMesh::Vec4uc(static_cast<unsigned char>(v.idx() % 251), 17, 200, 255));
    const auto file = dir_ / "coloured.ply";
    ASSERT_TRUE(OpenMesh::IO::write_mesh(coloured, file.string(),
                                         OpenMesh::IO::Options::Binary | OpenMesh::IO::Options::VertexColor));
    auto scan = import(file);
    ASSERT_TRUE(scan) << scan.error();
    EXPECT_TRUE(scan->scan.has_vertex_colours);
    const ToothMesh& mesh = scan->scan.components.front();
    std::size_t matching = 0;
    for (const auto v : mesh.vertices()) {
        const auto c = mesh.color(v);
        matching += c[1] == 17 && c[2] == 200;
    }
    EXPECT_EQ(matching, mesh.n_vertices());
}

TEST_F(ImporterTest, KeepsPerFaceColoursOfAnAsciiPlyAndSplitsComponents) {
    // Two tetrahedra apart from each other, every face with its own colour.
    const auto file = dir_ / "two_tetrahedra.ply";
    std::string ply = "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\n"
                      "element face 8\nproperty list uchar int vertex_indices\nproperty uchar red\nproperty uchar green\n"
                      "property uchar blue\nproperty uchar alpha\nend_header\n"
                      "0 0 0\n1 0 0\n0 1 0\n0 0 1\n5 0 0\n6 0 0\n5 1 0\n5 0 1\n";
    const int faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    for (int part = 0; part < 2; ++part)
        for (int f = 0; f < 4; ++f)
            ply += "3 " + std::to_string(faces[f][0] + 4 * part) + " " + std::to_string(faces[f][1] + 4 * part) + " " +
                   std::to_string(faces[f][2] + 4 * part) + " " + std::to_string(10 + part) + " " +
                   std::to_string(20 + f) + " 30 255\n";
    writeBytes(file, ply);
    auto scan = import(file);
    ASSERT_TRUE(scan) << scan.error();
    EXPECT_TRUE(scan->scan.has_face_colours);
    ASSERT_EQ(scan->scan.components.size(), 2u);
    std::set<int> greens;
    for (const ToothMesh& mesh : scan->scan.components) {
        EXPECT_EQ(mesh.n_faces(), 4u);
        for (const auto f : mesh.faces()) {
            EXPECT_EQ(mesh.color(f)[2], 30);
            greens.insert(mesh.color(f)[1]);
        }
    }
    EXPECT_EQ(greens, (std::set<int>{20, 21, 22, 23}));

    // Through the scene loader, each component becomes a tooth.
    std::vector<Tooth> teeth;
    auto summary = importScans(*registry_, {file}, teeth);
    ASSERT_TRUE(summary) << summary.error();
    EXPECT_EQ(teeth.size(), 2u);
    EXPECT_EQ(teeth[1].name(), "two_tetrahedra #2");
}

// Files from scanners are named by patient or order: every bundled and shared single-tooth scan,
// copied under a neutral name, gets its type (and, for incisors, its jaw) from its shape. Under
// its own name it gets the same, whatever the name says ("..._molars_t8.obj" is an incisor, ten
// times too large, and measured as it would be in millimetres).
TEST_F(ImporterTest, ATeethsTypeComesFromItsShapeNotItsFileName) {
    struct Case {
        std::filesystem::path file;
        ToothType type;
        std::optional<Jaw> jaw;  // where the shape tells it
    };
    std::vector<Case> cases = {{sampleIncisor(), ToothType::Incisor, Jaw::Upper}, {sampleMolar(), ToothType::Molar, std::nullopt}};
    if (std::filesystem::is_directory(sharedScansDir()))
        for (const Case& c : std::vector<Case>{{"incisor_upper_central_crown_U8_bluesky.stl", ToothType::Incisor, Jaw::Upper},
                                               {"incisor_upper_central_crown_lowpoly_molars_t8.obj", ToothType::Incisor, Jaw::Upper},
                                               {"molar_upper_first_crown_U3_bluesky.stl", ToothType::Molar, std::nullopt},
                                               {"molar_mandibular_with_roots_sgldbench.ply", ToothType::Molar, std::nullopt}})
            cases.push_back({sharedScansDir() / c.file, c.type, c.jaw});
    int k = 0;
    for (const Case& c : cases) {
        const auto neutral = dir_ / ("patient_0042_order_" + std::to_string(++k) + c.file.extension().string());
        std::filesystem::copy_file(c.file, neutral);
        for (const auto& file : {neutral, c.file}) {
            std::vector<Tooth> teeth;
            auto summary = importScans(*registry_, {file}, teeth);
            ASSERT_TRUE(summary) << summary.error();
            ASSERT_EQ(teeth.size(), 1u) << file;
            EXPECT_EQ(teeth[0].type(), c.type) << file << ": " << summary->front().kind;
            if (c.jaw) {
                EXPECT_EQ(teeth[0].jaw(), *c.jaw) << file << ": " << summary->front().kind;
            }
            // An incisor's estimated height axis points to its incisal edge, the blade (the
            // closed low-poly crown is wider at its cervical end, which the axis pointed to).
            if (c.type == ToothType::Incisor) {
                const ToothShape shape = measureToothShape(teeth[0].enamel(), teeth[0].heightAxis(), summary->front().size.suggested_scale);
                EXPECT_LT(shape.top_end.depth_mm, 0.45 * shape.top_end.width_mm) << file;
            }
            // Eq. 5's range is the type's.
            EXPECT_EQ(teeth[0].enamelThickness().t_max_mm, layers::defaultEnamelThickness(c.type).t_max_mm) << file;
            EXPECT_NE(summary->front().kind.find(std::string(toString(c.type)) + ", "), std::string::npos) << summary->front().kind;
        }
    }
    // The name still gives the jaw where the shape does not show it (a molar's).
    std::vector<Tooth> teeth;
    const auto named = dir_ / "molar_upper_7.ply";
    std::filesystem::copy_file(sampleMolar(), named);
    ASSERT_TRUE(importScans(*registry_, {named}, teeth));
    EXPECT_EQ(teeth[0].jaw(), Jaw::Upper);
}

TEST_F(ImporterTest, IgnoresAMissingMaterialLibraryInObj) {
    auto scan = import(sampleIncisor());
    ASSERT_TRUE(scan) << scan.error();
    ASSERT_EQ(scan->scan.components.size(), 1u);
    EXPECT_EQ(scan->scan.components[0].n_faces(), 3512u);  // 1,756 quads
}

TEST_F(ImporterTest, NamesTheFileAndTheProblemForBadFiles) {
    const auto missing = dir_ / "missing.stl";
    EXPECT_EQ(import(missing).error(), missing.string() + ": no such file");

    const auto empty = dir_ / "empty.stl";
    writeBytes(empty, "");
    EXPECT_EQ(import(empty).error(), empty.string() + ": the file is empty");

    const auto directory = dir_ / "folder.stl";
    std::filesystem::create_directory(directory);
    EXPECT_EQ(import(directory).error(), directory.string() + ": is a directory, not a file");

    const auto garbage = dir_ / "garbage.stl";
    std::mt19937 random(7);
    std::string bytes(10000, '\0');
    for (char& c : bytes) c = static_cast<char>(random());
    writeBytes(garbage, bytes);
    const std::string garbage_error = import(garbage).error();
    EXPECT_EQ(garbage_error.rfind(garbage.string() + ": not ", 0), 0u) << garbage_error;

    const auto binary_obj = dir_ / "binary.obj";
    writeBytes(binary_obj, bytes);
    EXPECT_EQ(import(binary_obj).error(), binary_obj.string() + ": not an OBJ file: it contains binary data");

    const auto text = dir_ / "notes.ply";
    writeBytes(text, "these are not the triangles you are looking for\n");
    EXPECT_EQ(import(text).error(), text.string() + ": not a PLY file: it does not start with \"ply\"");

    auto unknown = registry_->importerFor(dir_ / "scan.xyz");
    ASSERT_FALSE(unknown);
    EXPECT_EQ(unknown.error(), (dir_ / "scan.xyz").string() +
                                   ": no scan importer plugin reads '.xyz' files (supported: .stl, .ply, .obj, .off)");
}

TEST_F(ImporterTest, RefusesTruncatedFilesAndLyingHeaders) {
    auto molar = import(sampleMolar());
    ASSERT_TRUE(molar) << molar.error();
    const auto stl = writeMolarAs(*molar, dir_ / "molar.stl", OpenMesh::IO::Options::Binary);
    const std::string full = readBytes(stl);

    const auto truncated = dir_ / "truncated.stl";
    writeBytes(truncated, full.substr(0, full.size() / 2));
    const std::string truncated_error = import(truncated).error();
    EXPECT_NE(truncated_error.find("announces 14296 triangles (714884 bytes), but the file has 357442 bytes"), std::string::npos)
        << truncated_error;

    // A header that claims four billion triangles must not make anyone allocate for them.
    std::string lying = full;
    const std::uint32_t four_billion = 4000000000u;
    std::memcpy(lying.data() + 80, &four_billion, 4);
    const auto huge = dir_ / "huge_count.stl";
    writeBytes(huge, lying);
    EXPECT_NE(import(huge).error().find("announces 4000000000 triangles"), std::string::npos);

    std::string ply = readBytes(sampleMolar());
    const auto face_line = ply.find("element face  14296");
    ASSERT_NE(face_line, std::string::npos);
    ply.replace(face_line, std::strlen("element face  14296"), "element face 4000000000");
    const auto huge_ply = dir_ / "huge_count.ply";
    writeBytes(huge_ply, ply);
    EXPECT_NE(import(huge_ply).error().find("announces 4000000000 face elements"), std::string::npos)
        << import(huge_ply).error();

    const auto binary_ply = writeMolarAs(*molar, dir_ / "molar_binary.ply", OpenMesh::IO::Options::Binary);
    const std::string binary_bytes = readBytes(binary_ply);
    const auto truncated_ply = dir_ / "truncated_binary.ply";
    writeBytes(truncated_ply, binary_bytes.substr(0, binary_bytes.size() / 3));
    EXPECT_NE(import(truncated_ply).error().find("(truncated?)"), std::string::npos) << import(truncated_ply).error();
}

TEST_F(ImporterTest, SurvivesEveryTruncationOfEveryFormat) {
    // Whatever is left of a file, the importer returns a result or an error, never crashes.
    auto molar = import(sampleMolar());
    ASSERT_TRUE(molar) << molar.error();
    using O = OpenMesh::IO::Options;
    const std::vector<std::filesystem::path> files = {
        writeMolarAs(*molar, dir_ / "m.stl", O(O::Binary)), writeMolarAs(*molar, dir_ / "m_ascii.stl", O(O::Default)),
        writeMolarAs(*molar, dir_ / "m.ply", O(O::Binary)), sampleMolar(), writeMolarAs(*molar, dir_ / "m.obj", O(O::Default)),
        writeMolarAs(*molar, dir_ / "m.off", O(O::Default))};
    for (const auto& file : files) {
        const std::string bytes = readBytes(file);
        for (int tenth = 1; tenth < 10; ++tenth) {
            const auto cut = dir_ / ("cut" + std::to_string(tenth) + "_" + file.filename().string());
            writeBytes(cut, bytes.substr(0, bytes.size() * tenth / 10));
            auto scan = import(cut);
            if (scan) {
                ASSERT_FALSE(scan->scan.components.empty());
                EXPECT_LT(scan->scan.report.input_triangles, 14296u) << cut;
            } else {
                EXPECT_EQ(scan.error().rfind(cut.string() + ": ", 0), 0u) << scan.error();
            }
        }
    }
}

TEST_F(ImporterTest, RefusesNaNAndInfiniteCoordinates) {
    // A binary STL of two triangles, one corner NaN and one infinite: what a scanner's broken
    // export writes.
    std::string stl(80, ' ');
    const std::uint32_t triangles = 2;
    stl.append(reinterpret_cast<const char*>(&triangles), 4);
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    const float corners[2][9] = {{0, 0, 0, 1, 0, 0, nan, 1, 0}, {0, 0, 0, 1, 0, 0, 0, inf, 0}};
    for (const auto& corner : corners) {
        const float normal[3] = {0, 0, 1};
        const std::uint16_t attributes = 0;
        stl.append(reinterpret_cast<const char*>(normal), 12);
        stl.append(reinterpret_cast<const char*>(corner), 36);
        stl.append(reinterpret_cast<const char*>(&attributes), 2);
    }
    const auto file = dir_ / "nan.stl";
    writeBytes(file, stl);
    const std::string error = import(file).error();
    // How many corners OpenMesh's STL reader welds together is up to it (NaN compares unequal
    // to everything); the error must come either way.
    EXPECT_EQ(error.rfind(file.string() + ": ", 0), 0u) << error;
    EXPECT_NE(error.find(" vertices have NaN or infinite coordinates"), std::string::npos) << error;
}

// A damaged number ("nan388070", "2nan910194", "1.5inf") is not read as what its first
// characters give: every text format stops at the first one, naming its line, before any reader
// places a vertex far away (a stone arch with 19 such lines crossed itself 17 million times).
TEST_F(ImporterTest, ANumberThatIsNotWhollyAFiniteNumberIsAnErrorNamingItsLine) {
    const auto dir = sourceDir() / "tests" / "importer" / "regressions";
    const std::pair<const char*, const char*> cases[] = {
        {"obj_vertex_number_damaged_to_nan.obj", "line 5: the vertex holds \"nan388070\", not a finite number"},
        {"obj_vertex_number_with_nan_inside.obj", "line 4: the vertex holds \"2nan910194\", not a finite number"},
        {"ply_ascii_vertex_number_damaged_to_nan.ply", "vertex 2 (line 3 after the header) holds \"-nan058815\", not a finite number"},
        {"off_vertex_number_with_inf_inside.off", "line 7 should be a vertex, but holds \"1.5inf\", not a finite number"},
        {"stl_ascii_vertex_number_damaged_to_nan.stl", "line 26: the vertex holds \"nan\", not a finite number"},
    };
    for (const auto& [name, message] : cases) {
        const auto scan = import(dir / name);
        ASSERT_FALSE(scan) << name;
        EXPECT_EQ(scan.error(), (dir / name).string() + ": " + message);
    }
    // Well-formed numbers in every spelling the formats use still read.
    const auto file = dir_ / "spellings.obj";
    writeBytes(file,
               "v 0 0 +5\nv 5.0e0 0 0\nv 0 5 0 1\nv -5. 0 0\nv 0 -50E-1 0 0.9 0.8 0.7\nv .0 0 -5\nvn 0 0 1\nvt 0.5 0.5\n"
               "f 1 2 3\nf 1 3 4\nf 1 4 5\nf 1 5 2\nf 6 3 2\nf 6 4 3\nf 6 5 4\nf 6 2 5\n");
    const auto scan = import(file);
    ASSERT_TRUE(scan) << (scan ? "" : scan.error());
    ASSERT_EQ(scan->scan.components.size(), 1u);
    EXPECT_EQ(scan->scan.components[0].n_faces(), 8u);
}

// Inputs the fuzzers found (scripts/fuzz.sh), kept so that they stay fixed: each must give an
// error that names the file, or clean teeth, and never crash, hang or run out of memory.
TEST_F(ImporterTest, EveryInputTheFuzzersFoundGivesAnErrorOrTeeth) {
    const auto dir = sourceDir() / "tests" / "importer" / "regressions";
    std::size_t inputs = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        ++inputs;
        auto scan = import(entry.path());
        if (scan) EXPECT_FALSE(scan->scan.components.empty()) << entry.path();
        else EXPECT_EQ(scan.error().rfind(entry.path().string() + ": ", 0), 0u) << scan.error();
    }
    EXPECT_GE(inputs, 17u);
    // Numbers after a face's corners shifted OpenMesh's OFF reader into a 6 GB allocation.
    EXPECT_NE(import(dir / "off_face_with_numbers_after_its_corners.off").error().find("line 222: the face has more numbers than its 2 corners"),
              std::string::npos)
        << import(dir / "off_face_with_numbers_after_its_corners.off").error();
    // OpenMesh's OFF reader took a vertex for the counts when they were on the signature line.
    EXPECT_NE(import(dir / "off_counts_on_the_signature_line.off").error().find("the OFF signature line holds more than the signature"),
              std::string::npos);
    // OpenMesh's PLY reader hung on a format version it could not read.
    EXPECT_NE(import(dir / "ply_format_version_unreadable.ply").error().find("is not \"format TYPE 1.0\""), std::string::npos);
    // OpenMesh's ASCII PLY reader, like its OFF reader, reads a stream of words: a vertex line of
    // four numbers shifted the faces (four billion corners).
    EXPECT_NE(import(dir / "ply_ascii_vertex_line_with_four_numbers.ply").error().find(
                  "vertex 75 (line 76 after the header) has more values than the header gives it"),
              std::string::npos);
    // And its OFF reader hung on a signature followed by zero bytes.
    EXPECT_NE(import(dir / "off_signature_with_zero_bytes.off").error().find("is not an OFF signature"), std::string::npos);
    // OpenMesh's OFF reader took a coordinate for a face's corner count, four billion corners:
    // once after garbage in a vertex line, once after a vertex line of one number.
    EXPECT_NE(import(dir / "off_vertex_line_where_a_face_goes.off").error().find("line 23 should be a vertex, but holds"),
              std::string::npos);
    EXPECT_NE(import(dir / "off_vertex_line_with_one_number.off").error().find("line 29 contains binary data"),
              std::string::npos);
    // And its PLY reader read on for ever looking for an end_header line that was part of a word.
    EXPECT_NE(import(dir / "ply_end_header_inside_a_word.ply").error().find("no end_header line"), std::string::npos);
    // OpenMesh's OBJ reader stopped on an assertion at a face line that named no vertex (line
    // 288); the same fuzzed file has a damaged vertex before it, which now stops it first.
    EXPECT_NE(import(dir / "obj_face_line_with_junk_corners.obj").error().find("line 14: the vertex holds \"35.4792/dev/shm/opal-fuz\""),
              std::string::npos);
    // OpenMesh's PLY reader crashed (SEGV) on a header whose "element" line was mangled.
    EXPECT_NE(import(dir / "ply_property_of_no_element.ply").error().find("line 3 of the PLY header is not a PLY keyword"),
              std::string::npos);
    // A face of an ASCII PLY whose corner list ran into a vertex's coordinates.
    EXPECT_NE(import(dir / "ply_ascii_face_whose_count_reads_a_coordinate.ply").error().find(
                  "vertex 90 (line 91 after the header) holds \"3-.8019\", not a finite number"),
              std::string::npos)
        << import(dir / "ply_ascii_face_whose_count_reads_a_coordinate.ply").error();
    // An element of no properties takes no bytes, so no file size bounds its count: the walk
    // over the records, and OpenMesh's reader after it, looped once per announced record.
    EXPECT_NE(import(dir / "ply_binary_element_of_no_properties.ply").error().find(
                  "the PLY header's element \"empty\" has no properties but announces 9999999999999999999 of them"),
              std::string::npos)
        << import(dir / "ply_binary_element_of_no_properties.ply").error();
}

TEST_F(ImporterTest, RefusesOffFacesThatAreNotFaces) {
    const auto file = dir_ / "bad_index.off";
    writeBytes(file, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
    EXPECT_NE(import(file).error().find("line 6: the face's corner \"7\" is not one of the 3 vertices"), std::string::npos)
        << import(file).error();
    writeBytes(file, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n");
    EXPECT_NE(import(file).error().find("line 6: the face announces 4 corners but lists 3"), std::string::npos);
    writeBytes(file, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n0.5 0.5 0\n");
    EXPECT_NE(import(file).error().find("line 6 should be a face (a vertex count, then the indices), but starts with \"0.5\""),
              std::string::npos)
        << import(file).error();
    writeBytes(file, "OFF\n3 1 0\n0 0 0\n1 0 0 7 7\n0 1 0\n3 0 1 2\n");
    EXPECT_NE(import(file).error().find("line 4 should be a vertex of 3 numbers, but holds 5"), std::string::npos)
        << import(file).error();
    writeBytes(file, "OFF\n3 1 0\n0 0 0\n-64.194.053\n0 1 0\n3 0 1 2\n");
    EXPECT_NE(import(file).error().find("line 4 should be a vertex, but holds \"-64.194.053\""), std::string::npos)
        << import(file).error();
    writeBytes(file, "COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n3 0 1 2\n");
    EXPECT_TRUE(import(file)) << "a coloured OFF has its colours on the vertex lines: " << import(file).error();
    writeBytes(file, "OFF BINARY\n");
    EXPECT_NE(import(file).error().find("binary OFF files are not read"), std::string::npos);
    writeBytes(file, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    EXPECT_TRUE(import(file)) << import(file).error();
}

TEST_F(ImporterTest, RefusesPlyListsThatDoNotFitTheirRecord) {
    // Binary: a face whose corner count (an int here) claims four billion corners.
    std::string ply = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                      "property float z\nelement face 1\nproperty list int int vertex_indices\nend_header\n";
    const float corners[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    ply.append(reinterpret_cast<const char*>(corners), sizeof corners);
    const std::uint32_t huge = 4000000000u, index = 0;
    ply.append(reinterpret_cast<const char*>(&huge), 4);
    for (int i = 0; i < 3; ++i) ply.append(reinterpret_cast<const char*>(&index), 4);
    const auto file = dir_ / "huge_list.ply";
    writeBytes(file, ply);
    EXPECT_NE(import(file).error().find("face 0: the list \"vertex_indices\" announces 4000000000 values"), std::string::npos)
        << import(file).error();
    // ASCII: a corner beyond the vertices.
    writeBytes(file, "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                     "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n");
    EXPECT_NE(import(file).error().find("face 0: the corner \"3\" is not one of the 3 vertices"), std::string::npos)
        << import(file).error();
}

TEST_F(ImporterTest, SaysSoWhenAPlyIsAPointCloud) {
    const auto file = dir_ / "points.ply";
    writeBytes(file, "ply\nformat ascii 1.0\ncomment from a scanner\nelement vertex 3\nproperty float x\nproperty float y\n"
                     "property float z\nend_header\n0 0 0\n1 0 0\n0 1 0\n");
    EXPECT_EQ(import(file).error(), file.string() + ": the PLY file has no faces, only points (a point cloud?): Opal needs a surface");
}

TEST_F(ImporterTest, RefusesObjFacesThatNameNoVertex) {
    const auto file = dir_ / "faces.obj";
    writeBytes(file, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n");
    EXPECT_NE(import(file).error().find("line 4: the face's corner \"4\" is not one of the 3 vertices before it"), std::string::npos)
        << import(file).error();
    writeBytes(file, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n");
    EXPECT_NE(import(file).error().find("line 4: a face needs three corners, this one has 2"), std::string::npos);
    writeBytes(file, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3/1 -2/2/2 -1//3\n");
    EXPECT_TRUE(import(file)) << "relative indices and texture and normal indices are OBJ: " << import(file).error();
}

TEST_F(ImporterTest, DropsZeroAreaAndNonManifoldFacesOfAFileAndSaysSo) {
    // A closed tetrahedron, plus a face whose corners are on a line and a fin hung on one of the
    // tetrahedron's edges (three faces on one edge).
    const auto file = dir_ / "fin.obj";
    writeBytes(file,
               "v 0 0 0\nv 10 0 0\nv 0 10 0\nv 0 0 10\nv 5 0 0\nv 5 -10 5\n"
               "f 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\n"
               "f 1 5 2\n"    // zero area: 5 lies on the edge 1-2
               "f 1 2 6\n");  // the fin: a third face on edge 1-2
    auto scan = import(file);
    ASSERT_TRUE(scan) << scan.error();
    EXPECT_EQ(scan->scan.report.degenerate_faces_removed, 1u);
    EXPECT_GE(scan->scan.report.non_manifold_faces_removed, 1u);
    ASSERT_EQ(scan->scan.components.size(), 1u);
    EXPECT_EQ(scan->scan.components.front().n_faces(), 4u) << "the tetrahedron itself stays whole";
}

TEST_F(ImporterTest, ReadsAScanWhosePathIsNotAscii) {
    const auto dir = dir_ / "Zahnarztpraxis Müller" / "患者 12";
    std::filesystem::create_directories(dir);
    const auto file = dir / "Molar unten (geprüft).ply";
    std::filesystem::copy_file(sampleMolar(), file);
    auto scan = import(file);
    ASSERT_TRUE(scan) << scan.error();
    EXPECT_EQ(scan->scan.components.front().n_faces(), 14296u);
    const auto missing = dir / "fehlt.stl";
    EXPECT_EQ(import(missing).error(), missing.string() + ": no such file");
}

// Unreadable for the user who runs Opal. Root reads everything, so the import runs in a child
// process that has given up root (where the test runs as root, as in CI) for "nobody".
TEST_F(ImporterTest, NamesAFileThatCannotBeRead) {
    const auto file = dir_ / "locked.stl";
    std::filesystem::copy_file(sampleMolar(), file);
    std::filesystem::permissions(file, std::filesystem::perms::none);
    if (::getuid() == 0) std::filesystem::permissions(dir_, std::filesystem::perms::all);
    const std::string expected = file.string() + ": cannot be opened for reading (permission denied?)";
    int pipe_ends[2];
    ASSERT_EQ(::pipe(pipe_ends), 0);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        ::close(pipe_ends[0]);
        if (::getuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) ::_exit(3);
        const std::string error = import(file).error();
        const auto written = ::write(pipe_ends[1], error.data(), error.size());
        ::_exit(written == static_cast<ssize_t>(error.size()) ? 0 : 4);
    }
    ::close(pipe_ends[1]);
    std::string message;
    char buffer[512];
    for (ssize_t n; (n = ::read(pipe_ends[0], buffer, sizeof buffer)) > 0;) message.append(buffer, static_cast<std::size_t>(n));
    ::close(pipe_ends[0]);
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "the child could not give up root or write";
    EXPECT_EQ(message, expected);
    std::filesystem::permissions(file, std::filesystem::perms::owner_all);
}

TEST_F(ImporterTest, ReadsEverySharedScan) {
    OPAL_SKIP_WITHOUT_SHARED_SCANS();
    const struct {
        const char* file;
        std::size_t min_triangles;
        bool face_colours;
    } scans[] = {{"molar_mandibular_with_roots_sgldbench.ply", 14296, false},
                 {"molar_upper_first_crown_U3_bluesky.stl", 47872, false},
                 {"incisor_upper_central_crown_U8_bluesky.stl", 32000, false},
                 {"incisor_upper_central_crown_lowpoly_molars_t8.obj", 1756, false},
                 {"arch_upper_stone_model_scan_G0004555.obj", 53000, false},
                 {"arch_lower_intraoral_iosseg_027_L_16k.ply", 15900, true}};
    for (const auto& s : scans) {
        SCOPED_TRACE(s.file);
        auto scan = import(sharedScansDir() / s.file);
        ASSERT_TRUE(scan) << scan.error();
        std::size_t triangles = 0;
        for (const auto& mesh : scan->scan.components) triangles += mesh.n_faces();
        EXPECT_GE(triangles, s.min_triangles);
        EXPECT_EQ(scan->scan.has_face_colours, s.face_colours);
        for (const auto& mesh : scan->scan.components)
            for (const auto v : mesh.vertices()) ASSERT_NEAR(mesh.normal(v).norm(), 1.0f, 1e-3f);
    }
}
