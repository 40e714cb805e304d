// SANDWALL_LANE_INLINE: forces inlining of the small functions the contact law and
// the integrator are made of. Their lane versions (core/lanes.hpp) are only fast when
// every operation on lanes is inlined — a call passes its lanes through memory — and
// GCC's heuristics give up on the larger ones. Kept apart from lanes.hpp so that the
// headers of the law do not pull the SIMD library into every file that includes them.
#pragma once

#define SANDWALL_LANE_INLINE [[gnu::always_inline]] inline
