// DomainExchange: what a World that holds one part of a larger specimen asks of the
// other parts (docs/engine.md "Domain decomposition"). A World without one is the
// whole specimen, as always. With one, its spheres are those it owns plus ghosts —
// copies of other parts' spheres within reach of its own — kept in the order of the
// whole specimen's index, so that every pair is oriented, and every sphere's sum runs,
// as in one process: that is what keeps the bits for any number of parts.
// The World calls, in this order:
//   agree_rebuild    every step, with its own decision to rebuild the neighbours;
//   redistribute     at a rebuild, after the positions are wrapped and before the
//                    search: ownership by position, spheres and their contact
//                    histories sent to the parts that own or need them;
//   keeps_pair, owns while the rebuilt tables are filtered: a part lists the pairs
//                    with at least one of its own spheres and the wall candidates of
//                    its own spheres only;
//   update_ghosts    after the spheres moved: the ghosts take their owners' state;
//   update_ghost_radii after the radii changed (set_radii): the ghosts take their
//                    owners' radii, masses with them;
//   max, min, any,   reductions of values that order cannot change;
//   sum
//   sum_in_order     a sum over every part's terms in the order of their keys —
//                    the order one process adds them in (the recorded measures of
//                    the whole specimen, analysis/balance.hpp);
//   global_index     a sphere's index in the whole specimen (the keys' source);
//   global_body      a body's index among the whole specimen's clumps (a part
//                    holds the bodies it owns);
//   sum_walls        the walls' resultants over every part's contacts, in the whole
//                    specimen's candidate order;
//   add_work         the seconds this part spent on its spheres' and contacts' work
//                    in the step (the forces and the integration, no waiting): the
//                    measured cost the next cut balances.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace sandwall {

class World;

// A term of a sum in the whole specimen's order: terms are added by ascending key
// (lexicographic), wherever they are.
struct OrderedTerm {
  std::array<std::uint64_t, 2> key;
  double value;
};

class DomainExchange {
 public:
  virtual ~DomainExchange() = default;
  virtual bool agree_rebuild(bool local) = 0;
  virtual void redistribute(World& world) = 0;
  virtual bool owns(std::uint32_t sphere) const = 0;
  virtual bool keeps_pair(std::uint32_t first, std::uint32_t second) const = 0;
  virtual void update_ghosts(World& world) = 0;
  virtual void update_ghost_radii(World& world) = 0;
  virtual double max(double local) = 0;
  virtual double min(double local) = 0;
  virtual bool any(bool local) = 0;
  virtual std::uint64_t sum(std::uint64_t local) = 0;
  virtual double sum_in_order(std::vector<OrderedTerm> terms) = 0;
  virtual std::uint64_t global_index(std::uint32_t sphere) const = 0;
  virtual std::uint64_t global_body(std::uint32_t body) const = 0;
  virtual void sum_walls(World& world) = 0;
  virtual void add_work(double seconds) = 0;
};

}  // namespace sandwall
