#include "RecentDentines.h"

#include <iterator>

namespace opal::dentine {

// FNV-1a over the faces' corner indices.
std::uint64_t RecentDentines::connectivityOf(const ToothMesh& mesh) {
    std::uint64_t hash = 1469598103934665603ull;
    auto mix = [&](std::uint64_t value) { hash = (hash ^ value) * 1099511628211ull; };
    mix(mesh.n_vertices());
    for (const auto f : mesh.faces())
        for (const auto v : mesh.fv_range(f)) mix(std::uint64_t(v.idx()));
    return hash;
}

std::optional<RecentDentines::Match> RecentDentines::find(const Tooth& tooth, std::uint64_t connectivity,
                                                           const EnamelThickness& thickness, double max_moved_fraction) const {
    const ToothMesh& enamel = tooth.enamel();
    std::lock_guard lock(mutex_);
    for (auto entry = entries_.rbegin(); entry != entries_.rend(); ++entry) {
        if (entry->connectivity != connectivity || entry->height_axis != tooth.heightAxis() ||
            entry->thickness.t_min_mm != thickness.t_min_mm || entry->thickness.t_max_mm != thickness.t_max_mm)
            continue;
        Match match{entry->enamel, entry->dentine, entry->state, {}};
        const auto limit = std::size_t(max_moved_fraction * double(enamel.n_vertices()));
        for (const auto v : enamel.vertices()) {
            if (enamel.point(v) == entry->enamel->point(v)) continue;
            match.moved.push_back(v.idx());
            if (match.moved.size() > limit) break;  // too much has moved: an older entry may do
        }
        if (match.moved.size() <= limit) return match;
    }
    return std::nullopt;
}

void RecentDentines::remember(const Tooth& tooth, std::uint64_t connectivity, const EnamelThickness& thickness,
                              std::shared_ptr<const ToothMesh> dentine, std::shared_ptr<const OffsetState> state) {
    Entry entry{tooth.enamelShared(), std::move(dentine), std::move(state), connectivity, tooth.heightAxis(), thickness};
    std::lock_guard lock(mutex_);
    entries_.push_back(std::move(entry));
    // Of one mesh (one tooth, edit after edit, or at other thicknesses) the newest few only:
    // `find` takes the newest version it may update, and an older one only where the newer differ
    // from the tooth by more than it may. A crown sculpted stroke after stroke would otherwise fill
    // the memory with all its last versions, each with its hierarchy (16 MB for the 48k U3 crown).
    std::size_t same_mesh = 0;
    for (auto older = entries_.rbegin(); older != entries_.rend(); ++older)
        if (older->connectivity == connectivity && ++same_mesh > kKeptOfOneMesh) {
            entries_.erase(std::next(older).base());
            break;
        }
    if (entries_.size() > kKept) entries_.pop_front();
}

}  // namespace opal::dentine
