// Self-intersection of the deformed top surface: how many pairs of its segments cross. A check
// of self-contact (docs/physics.md, Self-contact: no surface node may end a step inside
// another cell), computed from positions alone, with no knowledge of the contact barrier; the
// contact term also refuses any trial state it finds crossed (its line search then backtracks:
// engine/contact/SurfaceContactTerm.hpp). Pure function: no Trilinos, no MPI.
#pragma once

#include <vector>

namespace gyrify {

// `top` holds the deformed top surface as a closed periodic polyline, 2 values (x, y) per node,
// nodes in increasing reference x; after the last node comes node 0 shifted by (width, 0).
// Returns the number of unordered pairs of non-adjacent segments (periodic images included)
// that intersect, touching included. Segments are swept in x (sorted by their left end), so the
// cost is O(n log n + pairs whose x-ranges overlap).
// Throws std::invalid_argument when top holds fewer than 4 nodes or width <= 0.
long count_self_intersections(const std::vector<double>& top, double width);

}  // namespace gyrify
