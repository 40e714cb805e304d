// World: spheres, walls and their contacts, advanced by a fixed sequence of stages
// (docs/engine.md "One step"):
//   1. neighbours   rebuild the pair and wall tables when something moved more than
//                   half the skin (history carried over);
//   2. contacts     one pass over the pair table and one over the wall table write
//                   each contact's force and moments;
//   3. gather       per sphere, in ascending contact order; per wall, in candidate
//                   order — the same sums for any thread count;
//   4. controllers  read wall resultants and set wall velocities;
//   5. integrate    Cundall damping, leapfrog, rotation; walls move.
// A sphere's integration needs only its own gathered force, and controllers act on
// walls, so the spheres are gathered and advanced right after the contact passes, in
// the same thread team, and the walls' gather, controllers and motion follow.
// Users build a World, add materials, spheres and walls, then call step() or run();
// the order of the stages is not theirs to get wrong.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sandwall/contact/material.hpp"
#include "sandwall/contact/pair_table.hpp"
#include "sandwall/core/domain.hpp"
#include "sandwall/dynamics/integrator.hpp"
#include "sandwall/particles/particle_store.hpp"
#include "sandwall/particles/spatial_order.hpp"
#include "sandwall/walls/wall.hpp"
#include "sandwall/walls/wall_contact_table.hpp"
#include "sandwall/world/clumps.hpp"
#include "sandwall/world/domain_exchange.hpp"
#include "sandwall/world/force_row_stores.hpp"
#include "sandwall/world/force_summing.hpp"
#include "sandwall/world/team_balance.hpp"

namespace sandwall {

// The Verlet skin a World takes where none is set, in mean radii: wide enough that
// the neighbour lists are rebuilt every few hundred steps of a quasi-static test.
inline constexpr double kSkinOfMeanRadius = 0.1;

struct WorldSettings {
  Vec3 gravity{};  // m/s²
  // -, α_d of paper eq. (7). Table 1 lists it with the material, but it is the
  // integrator's: it damps each sphere's resultant force and moment, not a contact.
  double local_damping = 0.08;
  double time_step = 0.0;         // s; 0 selects the automatic estimate
  double time_step_safety = 0.5;  // -, dt = safety × critical step (automatic mode)
  int time_step_interval = 100;   // steps between automatic re-estimates
  double skin = 0.0;              // m, Verlet skin; 0 selects kSkinOfMeanRadius × the mean radius
  int threads = 0;                // 0: OpenMP's default
  // Blow-up guard, checked with every time-step estimate: an overlap beyond this
  // fraction of the smaller radius stops the run. Mean quasi-static overlaps are
  // below 1 %, but with the soft contacts of Table 1 (E_c = 300 MPa) a small grain in
  // a strong force chain of a wall shear test at 500 kPa reached 20 %; half the radius
  // means the contacts no longer hold the grains apart.
  double max_overlap_fraction = 0.5;
  // Contacts and spheres computed kLanes at a time in SIMD lanes (core/lanes.hpp);
  // false computes them one by one — the same bits, slower: a check of the lanes.
  bool simd_lanes = true;
  ForceRowStores force_row_stores = ForceRowStores::automatic;
  // Where each sphere's contact forces are summed (force_summing.hpp; the same bits).
  ForceSumming force_summing = ForceSumming::automatic;
  // The cells of the Morton curve the spheres are sorted along (sort_spatially): a
  // World built now takes near_cubes; a state file keeps the rule of the run that wrote
  // it, so that its later sorts fall as they would have (world_state.cpp).
  MortonCells morton_cells = MortonCells::near_cubes;
  // Plane motion (a 2D run with spheres, as in YADE's blocked degrees of freedom):
  // the spheres move in the x–y plane and turn about z only — the force along z and
  // the torques about x and y are taken up by the constraint, and those velocity
  // components stay zero (docs/physics.md "Plane motion").
  bool planar = false;
};

class World {
 public:
  ParticleStore particles;
  std::vector<Material> materials;
  std::vector<Wall> walls;
  Domain domain;
  WorldSettings settings;

  PairTable pairs;
  WallContactTable wall_contacts;
  // Rigid bodies of member spheres (clumps.hpp); none in a World of spheres.
  Clumps clumps;

  // Controllers run after the forces are known and before the walls move (stage 4).
  // They read wall resultants and set wall velocities; the spheres of this step have
  // already been advanced when they run, so a controller must not change sphere forces.
  std::vector<std::function<void(World&)>> controllers;

  std::uint16_t add_material(const Material& m);
  std::size_t add_sphere(const Vec3& centre, double radius, std::uint16_t material = 0);
  std::size_t add_wall(Wall wall);
  // A clump's shape (clump_template.hpp), once for all the bodies of that shape;
  // returns its index.
  std::uint32_t add_clump_template(ClumpTemplate shape);
  // A rigid body of template `shape` at `size` times its size, with its centroid at
  // `centre` (m), turned by `orientation` (body → fixed frame), at rest, its members
  // spheres of `material`; returns the body's index. InputError in plane motion (not
  // built for bodies). set_radii grows a body as one (its members' radii in its
  // template's ratios).
  std::size_t add_clump(std::uint32_t shape, const Vec3& centre, const Quaternion& orientation = {},
                        std::uint16_t material = 0, double size = 1.0);

  // m³, of the grains: the spheres' own, a clump's union (its template's volume at its size).
  double solid_volume() const;
  // The grains: the spheres that are no clump's member, then the clumps.
  std::size_t grain_count() const;
  // m, each grain's diameter in that order: a sphere's, a clump's equivalent-volume one.
  std::vector<double> grain_diameters() const;

  // Reorders the spheres along a Morton curve of their current positions, in the
  // cells of settings.morton_cells, for memory locality (see spatial_order.hpp) and
  // for a split between threads that cuts the box across its longest axis
  // (sphere_team.cpp); `particles.id` keeps each sphere's original
  // index. At any time: every contact keeps its history (PairTable::renumber_spheres).
  // Sums over a sphere's contacts then run in another order, so the bits after a
  // reordering differ from those without it in the last places.
  void sort_spatially();
  // New index k holds the sphere formerly at order[k], contacts carried along.
  void reorder_spheres(const std::vector<std::uint32_t>& order);

  // Sets every sphere's radius (m, by index), its mass and inertia following: grains
  // grown in place while a specimen is prepared. Contacts keep their history; the
  // neighbour lists are rebuilt once the growth and drift since the last rebuild
  // could close the skin.
  void set_radii(const std::vector<double>& radius);

  // Validates the setup and builds laws, grids and the first neighbour lists. Called
  // by the first step(); call it explicitly to see input errors before running.
  void prepare();

  // Rebuilds the contact laws after materials or wall surfaces changed (e.g. the
  // compaction friction replaced by the test friction), keeping every contact's history.
  void update_materials();

  void step();
  void run(std::uint64_t steps);

  // The complete dynamic state — spheres, wall motion and resultants, both contact
  // tables with their history, materials, clock and neighbour bookkeeping — so that a
  // World built with the same walls and loaded from the file continues bit for bit as
  // the saved one would have. Written to a temporary file and renamed into place,
  // with a checksum (a damaged file is an InputError). `note` is stored with it and
  // returned by load_state: the scenario's record of the setup that wrote the state,
  // to check a loading configuration against (empty in files of format version 1).
  void save_state(const std::string& path, const std::string& note = {}) const;
  std::string load_state(const std::string& path);
  // The note of the state file at `path` after its checksum is verified, without
  // loading it (an InputError for a file that is not a state, damaged or truncated).
  static std::string verified_state_note(const std::string& path);

  // m, the skin prepare() takes when settings.skin is 0: a tenth of the mean radius.
  double automatic_skin() const;

  bool prepared() const { return prepared_; }
  double time() const { return time_; }  // s
  std::uint64_t step_count() const { return steps_; }
  double time_step() const { return dt_; }                    // s
  double critical_time_step() const { return critical_dt_; }  // s, last estimate
  std::uint64_t rebuild_count() const { return rebuilds_; }
  double skin() const { return skin_; }  // m, in use

  // Sphere–sphere contacts with positive overlap.
  std::size_t contact_count() const { return pairs.touching_count(); }
  double kinetic_energy() const;  // J, translational + rotational

  // Removes the spheres with remove[s] != 0 (e.g. grains that left the box) and every
  // contact they had; the others keep their order, contacts and history. Returns the
  // number removed.
  std::size_t remove_spheres(const std::vector<std::uint8_t>& remove);

  // Replaces the spheres and both contact tables of a prepared World — rows as a
  // rebuild leaves them: sorted, every index in range; their per-sphere indices are
  // derived here — with the spheres' places at the last rebuild, and keeps the clock
  // and the neighbour bookkeeping, so that the next step rebuilds when this World's
  // would have. How a decomposed specimen is cut into parts mid-run and put together
  // again for its state file (distributed/world_part.hpp).
  void replace_rows(ParticleStore spheres, PairTable pair_rows, WallContactTable wall_rows,
                    std::vector<Vec3> position_at_rebuild);

  // Makes this World one part of a specimen decomposed between processes
  // (domain_exchange.hpp); nullptr (the default) makes it the whole specimen. Set
  // before prepare(); the exchange must outlive the World's steps.
  void set_exchange(DomainExchange* exchange) { exchange_ = exchange; }
  DomainExchange* exchange() const { return exchange_; }
  // The spheres' positions at the last rebuild (the reference of the drift test).
  const std::vector<Vec3>& positions_at_rebuild() const { return position_at_rebuild_; }

  // Forces the next step to rebuild neighbour lists (after positions were edited).
  void invalidate_neighbors() { rebuild_needed_ = true; }

  // Whether the pair pass streams its force rows past the caches
  // (WorldSettings::force_row_stores; it decides on the table's current size).
  bool stream_force_rows() const;
  // Whether the last step summed each sphere's forces in the pair pass
  // (WorldSettings::force_summing; world/sphere_team.cpp decides each step).
  bool sums_in_pair_pass() const { return summing_; }
  // Spheres that pairs of two threads' ranges touch, which the last step, summing in
  // the pair pass, summed from their rows (world/sphere_team.cpp); 0 with one thread
  // and where the step gathered every sphere.
  std::size_t gathered_sphere_count() const { return summing_ ? gathered_spheres_.size() : 0; }
  // 64-bit FNV-1a hash of the dynamic state (positions, velocities, angular
  // velocities, rotations, wall translations): the determinism check.
  std::uint64_t state_hash() const;

  // Applies f(law) with the contact law of the material pair / of (material, wall).
  const AnyContactLaw& pair_law(std::uint16_t a, std::uint16_t b) const {
    return pair_laws_[static_cast<std::size_t>(a) * materials.size() + b];
  }
  const AnyContactLaw& wall_law(std::uint16_t m, std::uint32_t w) const {
    return wall_laws_[static_cast<std::size_t>(m) * walls.size() + w];
  }

 private:
  bool prepared_ = false;
  bool rebuild_needed_ = true;
  double time_ = 0.0;
  std::uint64_t steps_ = 0;
  double dt_ = 0.0;
  double critical_dt_ = 0.0;
  double skin_ = 0.0;
  std::uint64_t rebuilds_ = 0;
  std::vector<AnyContactLaw> pair_laws_;
  std::vector<AnyContactLaw> wall_laws_;
  bool uniform_pair_law_ = false;
  std::vector<Vec3> position_at_rebuild_;
  std::vector<Vec3> wall_translation_at_rebuild_;
  double max_sphere_drift2_ = 0.0;      // m², since the last rebuild
  Clumps::MemberStates member_states_;  // the clumps' members before a step (Clumps::advance)
  // m², the largest squared move since the last rebuild of a sphere that is no clump's member.
  double free_sphere_drift2() const;
  double radius_growth_ = 0.0;     // m, largest growth of a radius since the last rebuild (set_radii)
  double wall_grid_radius_ = 0.0;  // m, the R_max the mesh grids were built for
  TeamBalance balance_;            // the team's split of a step (advance_spheres)
  // The team's ranges: thread t owns spheres [team_split_[t], team_split_[t + 1]) and
  // the pairs whose first sphere is one of them (world/sphere_team.cpp).
  std::vector<std::size_t> team_split_;
  // Spheres that pairs of two ranges touch, marked 1 (empty with one thread), and
  // the same in a list; the split and index generation they were found for.
  std::vector<std::uint8_t> gathered_;
  std::vector<std::uint32_t> gathered_spheres_;
  std::vector<std::size_t> gathered_split_;
  std::uint64_t gathered_generation_ = 0;
  DomainExchange* exchange_ = nullptr;

  void validate() const;
  // Before the first step (prepare): every radius a size in metres; no two spheres
  // on one centre or past the blow-up guard (InputErrors naming them).
  void check_sizes() const;
  void check_first_overlaps() const;
  // A state read from a file is consistent before anything indexes with it
  // (world_state.cpp); an InputError naming `path` if not.
  void check_loaded_state(const std::string& path) const;
  void build_laws();
  // The mesh walls' grids, with cells of 2·R_max + skin: R_max of the spheres now, or
  // `for_radius` if it is not negative (the R_max a loaded state's grids were built for).
  void build_wall_grids(double for_radius = -1.0);
  // Visits every array and scalar of the dynamic state (save_state / load_state).
  template <class IO>
  void state_fields(IO& io, std::uint32_t version);
  void rebuild_neighbors();
  // Renumbers both contact tables (new_index as in PairTable::renumber_spheres) and
  // rebuilds the neighbours.
  void renumber_contacts(const std::vector<std::uint32_t>& new_index);
  // Stages 2, 3 and 5 for the spheres, and the walls' force sums, in one thread
  // team (world/sphere_team.cpp).
  void advance_spheres();
  // The two ways of a step (world/sphere_team.cpp): the pair pass writes rows and
  // each sphere gathers its own; or the pair pass sums them into the spheres.
  void advance_gathered(int team);
  void advance_summed(int team);
  // Whether this step sums in the pair pass (WorldSettings::force_summing); splits the
  // team for it where it may.
  bool choose_summing(int team);
  bool summing_ = false;
  // After either: stops on a mesh candidate with too many features or a failed
  // integration, else keeps the step's drift.
  void finish_team(std::size_t overflow, const IntegrationResult& checks);
  // The summing team's ranges for this step, and the gathered spheres where they moved.
  void split_team(int team);
  // The spheres of [begin, end) that are not gathered: walls added, moved, in runs.
  void finish_summed_spheres(std::size_t begin, std::size_t end, IntegrationResult& checks);
  // The passes over ranges of rows (contact_forces.cpp). compute_wall_forces returns
  // the first candidate in the range that touches more mesh features than it has
  // slots, or kNoOverflow.
  // `sum`: the pair pass adds each contact to its spheres that are not gathered.
  void compute_pair_forces(std::size_t begin, std::size_t end, bool sum);
  std::size_t compute_wall_forces(std::size_t begin, std::size_t end);
  [[noreturn]] void throw_wall_overflow(std::size_t candidate) const;
  // Spheres [begin, end): their sums started at m·g and zero torque, for the pair
  // pass to add to; their walls' forces added once it has.
  void start_force_sums(std::size_t begin, std::size_t end);
  Vec3 summing_gravity() const;
  void add_wall_forces(std::size_t begin, std::size_t end);
  // Spheres [begin, end): their forces summed from the rows, walls included (the
  // gathered spheres).
  void gather_sphere_forces(std::size_t begin, std::size_t end);
  void gather_wall_forces();
  [[noreturn]] void throw_integration_failure(const IntegrationResult& checks) const;
  void update_time_step();
  // A part of a decomposed specimen after its spheres moved: ghosts updated, the
  // drift reduced over every part, the walls' sums taken over every part.
  void exchange_after_motion();
  static constexpr std::size_t kNoOverflow = static_cast<std::size_t>(-1);
};

}  // namespace sandwall
