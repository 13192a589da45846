// A save killed at any moment (kill -9 in the middle of the write) never damages the file that
// was there: the file is always one whole version, the old one or the new one.
#include "FileBytes.h"
#include "SampleMeshes.h"
#include "TestPaths.h"

#include "opal/io/Image.h"
#include "opal/io/MeshFile.h"

#include <OpenMesh/Core/IO/MeshIO.hh>

#include <gtest/gtest.h>

#include <csignal>
#include <cstring>
#include <fstream>
#include <random>
#include <sys/wait.h>
#include <unistd.h>

using namespace opal;
using namespace opal::test;

namespace {


// Kills a child that saves `save(k)` over `target` again and again, at random moments, and
// checks after each kill that the target is one of the versions whole.
template <typename Save>
void killDuringSaves(const std::filesystem::path& target, const std::vector<std::string>& versions, Save save,
                     int kills) {
    std::mt19937 random(11);
    std::uniform_int_distribution<int> microseconds(0, 40000);
    int killed_mid_write = 0;
    for (int k = 0; k < kills; ++k) {
        const pid_t child = ::fork();
        ASSERT_GE(child, 0);
        if (child == 0) {
            for (std::size_t i = 0;; ++i)
                if (!save(i % versions.size())) ::_exit(3);
        }
        ::usleep(static_cast<useconds_t>(microseconds(random)));
        ::kill(child, SIGKILL);
        int status = 0;
        ::waitpid(child, &status, 0);
        ASSERT_TRUE(WIFSIGNALED(status)) << "the saving child stopped by itself: " << status;
        const std::string bytes = readBytes(target);
        const bool whole = std::find(versions.begin(), versions.end(), bytes) != versions.end();
        ASSERT_TRUE(whole) << "after kill " << k << " the file is " << bytes.size() << " bytes, no version of it";
        // What a killed save leaves is its temporary file, beside the target and never it.
        for (const auto& entry : std::filesystem::directory_iterator(target.parent_path()))
            if (entry.path() != target && entry.path().filename().string().rfind(target.filename().string() + ".tmp-", 0) == 0) {
                ++killed_mid_write;
                std::filesystem::remove(entry.path());
            }
    }
    EXPECT_GT(killed_mid_write, 0) << "no kill landed inside a write: the test proved nothing";
}

}  // namespace

TEST(AtomicSave, AMeshSaveKilledAtAnyMomentLeavesAWholeFile) {
    const auto dir = scratchDir("atomic-mesh");
    ToothMesh a = sampleMolarMesh();
    ToothMesh b = a;
    for (const auto v : b.vertices()) b.point(v) *= 1.01f;
    const auto target = dir / "crown.obj";  // text: the slowest write, the widest window
    std::vector<std::string> versions;
    for (const ToothMesh* mesh : {&a, &b}) {
        ASSERT_TRUE(writeMesh(target, *mesh));
        versions.push_back(readBytes(target));
    }
    ASSERT_NE(versions[0], versions[1]);
    const ToothMesh* meshes[] = {&a, &b};
    killDuringSaves(target, versions, [&](std::size_t i) { return static_cast<bool>(writeMesh(target, *meshes[i])); }, 40);
}

TEST(AtomicSave, AnImageSaveKilledAtAnyMomentLeavesAWholeFile) {
    const auto dir = scratchDir("atomic-image");
    std::vector<FloatImage> images(2);
    for (std::size_t i = 0; i < images.size(); ++i) {
        images[i].width = 1024;
        images[i].height = 768;
        images[i].pixels.resize(std::size_t(1024) * 768 * 4);
        std::mt19937 random(static_cast<unsigned>(i));
        for (float& p : images[i].pixels) p = static_cast<float>(random() % 256) / 255.0f;  // noise: slow to compress
    }
    const auto target = dir / "for-the-patient.png";
    std::vector<std::string> versions;
    for (const FloatImage& image : images) {
        ASSERT_TRUE(writeImage(target, image));
        versions.push_back(readBytes(target));
    }
    killDuringSaves(target, versions, [&](std::size_t i) { return static_cast<bool>(writeImage(target, images[i])); }, 30);
}

