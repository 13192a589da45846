#pragma once
// One tooth's light transport through its own shape (optics/SurfaceTransport.h), walked from
// samples of its enamel (layers/TransportSamples.h) when its surfaces or its material change, and
// read out per vertex of the uploaded enamel for the environment of the moment: what each vertex
// sends out, per part (enamel, dentine, far side), before it leaves through the front face.
//
// The walk takes seconds: it runs on a worker of its own, in passes of a few paths each, and each
// pass's running mean can be read as soon as it is done, so that the picture refines as a path
// tracer's does; a newer request cancels an older one. Until the first pass is done the last
// walk's light stays readable where the vertices are the same (an edit that moved some of them:
// their light a dab out of date), and nothing where they are not (the shading then falls back on
// its layered tables). A walk asked for with `wait` is made whole before the request returns
// (what a written image does). A finished walk is kept on disk (SurfaceTransport.h): a scan
// opened again shows its light at once.

#include "opal/layers/SkyCone.h"
#include "opal/layers/TransportSamples.h"
#include "opal/mesh/ToothMesh.h"
#include "opal/optics/SurfaceTransport.h"
#include "opal/scene/Material.h"

#include <glm/vec4.hpp>

#include <array>
#include <memory>
#include <thread>
#include <vector>

namespace opal {

// How much of the walk is made: samples per tooth, passes and paths per pass (per sample and
// channel). `Full` is the picture; `Draft` a fiftieth of its cost, for machines too slow for it
// and for tests of what is not the light itself; `Off` leaves the shading to its tables.
// $OPAL_SURFACE_TRANSPORT (full, draft, off) chooses; full where it is not set.
struct TransportQuality {
    std::size_t samples = 1500;
    int passes = 8;
    int paths_per_pass = 32;
    bool on = true;
    static TransportQuality fromEnvironment();
};

class ToothTransport {
public:
    // The surfaces as uploaded: the enamel closed (the scan's vertices, then the caps' corners,
    // copies of the scan's with the cap's own normal), the dentine closed (or empty). The samples
    // are chosen among all of the enamel's vertices, so that a cap over an open margin, whose
    // corners face the cap's way, reads walks that started on the cap.
    struct Surfaces {
        optics::ToothShape shape;
        double enamel_area_mm2 = 0.0;
    };
    ToothTransport() = default;
    ToothTransport(ToothTransport&&) = default;
    ToothTransport& operator=(ToothTransport&&) = default;
    // Cancels the walks still running and waits for them (a fraction of a second: they stop
    // between points).
    ~ToothTransport();

    bool requestedFor(const std::shared_ptr<const ToothMesh>& enamel, const std::shared_ptr<const ToothMesh>& dentine,
                      const Material& material) const {
        return requested_ && enamel_ == enamel && dentine_ == dentine && material_ == material;
    }
    void request(std::shared_ptr<const ToothMesh> enamel, std::shared_ptr<const ToothMesh> dentine, const Material& material,
                 std::shared_ptr<const Surfaces> surfaces, bool wait);
    // Takes the newest pass of the walk asked for last: true if one was taken.
    bool collect();
    bool pending() const { return job_ != nullptr; }

    // Per vertex of the uploaded enamel (caps included), of the walk last taken, kVertexLight
    // vec4s: the light of each part (rgb; w 1), then the slope of the whole light over the
    // direction it leaves in (optics/SurfaceTransport.h: s, in the scene's frame, one for the
    // parts and channels together), then the sky cone (layers/SkyCone.h: axis, not quite unit
    // where samples of different axes meet, and openness). Empty before any walk.
    static constexpr std::size_t kVertexLight = 5;
    // The paths a sample from which the slope is taken in full (the full walk's, TransportQuality).
    static constexpr int kFullSlopePaths = 256;
    std::vector<glm::vec4> vertexLight(const std::array<glm::dvec3, optics::kHarmonics>& environment) const;
    // The vertices (walls and caps) of the surface the walk last taken was made on.
    std::size_t vertexCount() const { return walked_ ? walked_->samples.nearest.size() : 0; }
    double walkMs() const { return walked_ ? walked_->ms : 0.0; }

    struct Walk {
        layers::TransportSamples samples;
        optics::SurfaceTransport transport;  // the running mean of the passes done
        std::vector<glm::vec3> normals;      // per sample: its frame's (optics::pointFrame)
        std::vector<layers::SkyCone> sky;    // per sample
        int passes = 0;                      // done so far
        int paths = 0;                       // per sample and channel, in the passes done
        double ms = 0.0;                     // since the walk began
    };
    // The passes taken of the walk asked for last (0 while the light shown is an older walk's).
    int passesOfRequest() const { return walked_ && walked_for_request_ ? walked_->passes : 0; }
    struct Job;

private:
    std::shared_ptr<const ToothMesh> enamel_, dentine_;
    Material material_;
    bool requested_ = false;
    std::shared_ptr<Job> job_;
    std::shared_ptr<const Walk> walked_;
    bool walked_for_request_ = false;  // walked_ is of the walk asked for last
    // The workers of the walks asked for, the last one's first: cancelled ones finish on their
    // own and are joined as they do.
    struct Worker {
        std::shared_ptr<Job> job;
        std::thread thread;
    };
    std::vector<Worker> workers_;
    void joinFinishedWorkers();
};

}  // namespace opal
