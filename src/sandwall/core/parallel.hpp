// When a loop is worth a thread team. Below this many items the fork/join of an
// OpenMP region costs more than the work; results do not depend on it, since every
// parallel loop writes disjoint outputs and reduces in a fixed order.
#pragma once

#include <cstddef>

namespace sandwall {

inline constexpr std::size_t kParallelMinItems = 1024;

}  // namespace sandwall
