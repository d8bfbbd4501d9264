#pragma once
// Split the particles into compact, connected subdomains of about `target_size` particles:
// the cores of the overlapping subdomains over which the near-contact preconditioner can be
// split (src/mobility/near_contact_preconditioner.hpp), so that its Cholesky factor, and the
// cost of each triangular solve, grows linearly with N instead of like a 3D mesh's
// (docs/performance.md, "Scaling with N").
//
// Greedy graph growing on the pair graph (the neighbour-list pairs, i.e. particles within
// 2 + h_c + skin): breadth-first search from a seed until the subdomain holds target_size
// particles; the next seed is an unassigned neighbour of the subdomains grown so far, so that
// subdomains pack like the layers of an onion rather than leaving scattered holes. Fragments
// smaller than target_size / 4, left where growth ran out of room, join the neighbouring
// subdomain they share most pairs with. Deterministic: the result depends only on the pairs
// and their order.
#include <span>
#include <vector>

#include "lubdyn/geometry/neighbour_list.hpp"

namespace lubdyn::mobility {

/// Subdomain index (0, 1, ...) of each particle. target_size <= 0 or >= particles: all 0.
std::vector<int> grow_subdomains(int particles, std::span<const geometry::NeighbourPair> pairs,
                                 int target_size);

}  // namespace lubdyn::mobility
