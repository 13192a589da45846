#pragma once
// The faces around one vertex grouped into fans: two faces are in one fan where a chain of them,
// each sharing an edge from the vertex with the next, joins them. A manifold vertex has one fan
// (or none, a lone face); a vertex where two fans meet at one point only (a "bowtie": an open
// sheet's cut edge that touches itself, or faces left out around it) has more, and no edge joins
// them, so that to the dentine offset and to any crossing check they are faces that touch. The
// scan's clean-up gives each fan a vertex of its own; the robust dentine leaves hanging fans out.

#include <array>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <vector>

namespace opal {

// `corners[i]` the three vertex ids of the i-th face around `v`. Writes each face's fan, numbered
// from 0 in the order of the faces' first appearance, into `fan` and returns how many fans there
// are. (Union-find over the pairs: the faces around one vertex are a handful.)
inline int vertexFans(std::uint32_t v, const std::vector<std::array<std::uint32_t, 3>>& corners, std::vector<int>& fan) {
    const std::size_t n = corners.size();
    std::vector<std::size_t> parent(n);
    std::iota(parent.begin(), parent.end(), std::size_t(0));
    auto root = [&](std::size_t i) {
        while (parent[i] != i) i = parent[i] = parent[parent[i]];
        return i;
    };
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j) {
            bool shared = false;
            for (const std::uint32_t a : corners[i])
                for (const std::uint32_t b : corners[j]) shared = shared || (a == b && a != v);
            if (shared) parent[root(i)] = root(j);
        }
    fan.assign(n, -1);
    std::vector<int> number_of_root(n, -1);
    int fans = 0;
    for (std::size_t i = 0; i < n; ++i) {
        int& number = number_of_root[root(i)];
        if (number < 0) number = fans++;
        fan[i] = number;
    }
    return fans;
}

}  // namespace opal
