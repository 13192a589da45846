#pragma once
// The teeth the robust builder made dentines for lately, so that a tooth that comes back with
// some of its vertices moved (an edit) is updated where the edit reaches instead of built anew.
// Safe to use from several threads (the GUI builds off its UI thread).

#include "RobustOffset.h"

#include "opal/mesh/ToothMesh.h"
#include "opal/scene/Tooth.h"

#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

namespace opal::dentine {

class RecentDentines {
public:
    struct Match {
        std::shared_ptr<const ToothMesh> enamel, dentine;  // as they were built
        std::shared_ptr<const OffsetState> state;           // what the build found at each vertex
        std::vector<int> moved;                            // vertices the enamel has moved since
    };

    // A fingerprint of the mesh's triangles (not of its positions): equal for an edited copy.
    static std::uint64_t connectivityOf(const ToothMesh& mesh);

    // A dentine built for the same mesh (`connectivity`, of the tooth's enamel), height axis and
    // thickness, of which at most `max_moved_fraction` of the vertices have moved since.
    std::optional<Match> find(const Tooth& tooth, std::uint64_t connectivity, const EnamelThickness& thickness,
                              double max_moved_fraction) const;
    void remember(const Tooth& tooth, std::uint64_t connectivity, const EnamelThickness& thickness,
                  std::shared_ptr<const ToothMesh> dentine, std::shared_ptr<const OffsetState> state);

private:
    struct Entry {
        std::shared_ptr<const ToothMesh> enamel, dentine;
        std::shared_ptr<const OffsetState> state;
        std::uint64_t connectivity = 0;
        glm::dvec3 height_axis{0.0};
        EnamelThickness thickness;
    };
    static constexpr std::size_t kKept = 32;         // a full arch of separate teeth, twice
    static constexpr std::size_t kKeptOfOneMesh = 2;  // versions of one mesh

    mutable std::mutex mutex_;
    std::deque<Entry> entries_;
};

}  // namespace opal::dentine
