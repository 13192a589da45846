#pragma once
// Which parts of a tooth an edit can reach: the points within a distance of the edited ones, on a
// coarse grid (cells a sixth of the distance wide), so that it costs next to nothing and errs
// only on the side of taking in a little more.

#include <glm/vec3.hpp>

#include <array>
#include <vector>

namespace opal::dentine {

class EditReach {
public:
    // `seeds`: the edited points (where they are now and where they were); `box_min`/`box_max`:
    // a box around everything that will be asked about.
    EditReach(const std::vector<glm::dvec3>& seeds, double distance, const glm::dvec3& box_min, const glm::dvec3& box_max);

    // Whether `p` may lie within the distance of a seed (true for every point that does).
    bool reaches(const glm::dvec3& p) const;

private:
    std::array<int, 3> cellOf(const glm::dvec3& p) const;

    glm::dvec3 origin_{0.0}, end_{0.0};  // the grid's corners
    double cell_ = 1.0;
    std::array<int, 3> size_{};
    std::vector<char> reached_;
};

}  // namespace opal::dentine
