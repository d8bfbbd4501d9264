#pragma once
// A numbering of the particles by position, for the mobility solve's storage
// (mobility/resistance_matrix.hpp): particles sorted by slabs of the velocity-gradient
// direction y, then by columns along z within a slab, then by x. Neighbours in space are then
// close in the numbering, and a contiguous run of the numbering — what an OpenMP thread's
// static share of a loop over particles is — is one slab of the box: the particles a thread
// writes are, but for those near its slab's two faces, the ones its rows read, so that far
// fewer cache lines move between the cores in each CG iteration (docs/performance.md, "Scaling
// with threads").
#include <span>
#include <vector>

#include "lubdyn/geometry/shear_box.hpp"

namespace lubdyn::geometry {

/// order[s] = the particle at position s: sorted by (⌊y/cell⌋, ⌊z/cell⌋, x, index) of the
/// positions folded into the primary cell at `strain` (unchanged for an unbounded domain).
/// Deterministic: depends only on the positions, the strain and `cell` (> 0).
std::vector<int> slab_order(const ShearBox& box, std::span<const double> positions, double strain, double cell);

}  // namespace lubdyn::geometry
