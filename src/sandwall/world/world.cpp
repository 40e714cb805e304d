#include "sandwall/world/world.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>

#include "sandwall/contact/neighbor_search.hpp"
#include "sandwall/core/error.hpp"
#include "sandwall/core/fnv_hash.hpp"
#include "sandwall/core/parallel.hpp"
#include "sandwall/dynamics/integrator.hpp"
#include "sandwall/particles/spatial_order.hpp"
#include "sandwall/world/time_step.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace sandwall {

std::uint16_t World::add_material(const Material& m) {
  materials.push_back(m);
  prepared_ = false;
  return static_cast<std::uint16_t>(materials.size() - 1);
}

std::size_t World::add_sphere(const Vec3& centre, double radius, std::uint16_t material) {
  if (!(radius > 0.0) || !std::isfinite(radius))
    throw InputError(
        fmt::format("sphere {}: radius must be a positive finite number, got {:.4g}", particles.size(), radius));
  if (!is_finite(centre)) throw InputError("sphere " + std::to_string(particles.size()) + ": centre is not finite");
  if (material >= materials.size())
    throw InputError("sphere " + std::to_string(particles.size()) + ": material index " + std::to_string(material) +
                     " does not exist (add the material first)");
  rebuild_needed_ = true;
  if (!clumps.body_of.empty()) clumps.body_of.push_back(Clumps::kNoBody);
  return particles.add(centre, radius, materials[material].density, material);
}

std::uint32_t World::add_clump_template(ClumpTemplate shape) {
  clumps.templates.push_back(std::move(shape));
  return static_cast<std::uint32_t>(clumps.templates.size() - 1);
}

std::size_t World::add_clump(std::uint32_t shape, const Vec3& centre, const Quaternion& orientation,
                             std::uint16_t material, double size) {
  const std::string body = "clump " + std::to_string(clumps.size());
  if (shape >= clumps.templates.size())
    throw InputError(body + ": template " + std::to_string(shape) + " does not exist (add the template first)");
  if (!is_finite(centre)) throw InputError(body + ": centre is not finite");
  if (material >= materials.size())
    throw InputError(body + ": material index " + std::to_string(material) +
                     " does not exist (add the material first)");
  if (settings.planar) throw InputError(body + ": clumps in plane motion are not built (their members turn in 3D)");
  if (!(size > 0.0) || !std::isfinite(size))
    throw InputError(fmt::format("{}: size {:.6g} is not positive", body, size));
  const double n = std::sqrt(orientation.w * orientation.w + norm2(orientation.v));
  if (!(std::abs(n - 1.0) < 1e-9))
    throw InputError(fmt::format("{}: orientation is not a unit quaternion (|q| = {:.12g})", body, n));
  rebuild_needed_ = true;
  return clumps.add(particles, shape, centre, orientation, materials[material].density, material, size);
}

std::size_t World::add_wall(Wall wall) {
  walls.push_back(std::move(wall));
  prepared_ = false;
  rebuild_needed_ = true;
  return walls.size() - 1;
}

void World::sort_spatially() {
  if (particles.size() == 0) return;
  Vec3 lo = particles.position[0], hi = lo;
  for (const Vec3& p : particles.position)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  reorder_spheres(morton_order(particles.position, lo, hi, settings.morton_cells));
}

void World::reorder_spheres(const std::vector<std::uint32_t>& order) {
  if (exchange_) throw InputError("spheres cannot be reordered in one part of a decomposed specimen");
  particles.permute(order);
  clumps.renumber(order);
  if (!prepared_) return;
  std::vector<std::uint32_t> new_index(order.size());
  for (std::uint32_t k = 0; k < order.size(); ++k) new_index[order[k]] = k;
  renumber_contacts(new_index);
}

void World::renumber_contacts(const std::vector<std::uint32_t>& new_index) {
  pairs.renumber_spheres(new_index);
  wall_contacts.renumber_spheres(new_index);
  // A rebuild now restores the gather indices, merging the renumbered history.
  rebuild_neighbors();
}

double World::free_sphere_drift2() const {
  double worst = 0.0;
  if (position_at_rebuild_.size() != particles.size()) return worst;
  for (std::size_t i = 0; i < particles.size(); ++i)
    if (clumps.body_of[i] == Clumps::kNoBody)
      worst = std::max(worst, norm2(particles.position[i] - position_at_rebuild_[i]));
  return worst;
}

double World::solid_volume() const {
  if (clumps.empty()) return particles.solid_volume();
  double v = 0.0;
  for (std::size_t i = 0; i < particles.size(); ++i)
    if (clumps.body_of[i] == Clumps::kNoBody) {
      const double r = particles.radius[i];
      v += 4.0 / 3.0 * std::numbers::pi * r * r * r;
    }
  return v + clumps.volume();
}

std::size_t World::grain_count() const { return particles.size() - clumps.member.size() + clumps.size(); }

std::vector<double> World::grain_diameters() const {
  std::vector<double> d;
  d.reserve(grain_count());
  for (std::size_t i = 0; i < particles.size(); ++i)
    if (clumps.body_of.empty() || clumps.body_of[i] == Clumps::kNoBody) d.push_back(2.0 * particles.radius[i]);
  for (std::size_t b = 0; b < clumps.size(); ++b)
    d.push_back(clumps.templates[clumps.shape[b]].equivalent_diameter * clumps.scale[b]);
  return d;
}

void World::set_radii(const std::vector<double>& radius) {
  if (radius.size() != particles.size()) throw InputError("set_radii: one radius per sphere");
  double growth = 0.0, r_max = 0.0;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    if (!clumps.body_of.empty() && clumps.body_of[i] != Clumps::kNoBody) continue;  // with its body, below
    if (exchange_ && !exchange_->owns(static_cast<std::uint32_t>(i))) continue;     // its owner's, below
    growth = std::max(growth, radius[i] - particles.radius[i]);
    r_max = std::max(r_max, radius[i]);
    particles.set_radius(i, radius[i], materials[particles.material[i]].density);
  }
  // A body grows as one: its members' radii must keep its template's ratios; its
  // members move outwards with its size.
  for (std::size_t b = 0; b < clumps.size(); ++b) {
    const ClumpTemplate& t = clumps.templates[clumps.shape[b]];
    const std::uint32_t first = clumps.member_start[b];
    const double size = radius[clumps.member[first]] / t.members[0].radius;
    for (std::uint32_t k = first; k < clumps.member_start[b + 1]; ++k) {
      const double r = radius[clumps.member[k]];
      if (!(std::abs(r / (size * t.members[k - first].radius) - 1.0) < 1e-12))
        throw InputError(
            fmt::format("set_radii: sphere {} is a member of clump {}, whose members grow together: its "
                        "radius must be {:.6g} m with the body's others",
                        clumps.member[k], b, size * t.members[k - first].radius));
      r_max = std::max(r_max, r);
    }
    const double density = materials[particles.material[clumps.member[first]]].density;
    growth = std::max(growth, clumps.resize(particles, b, size, density));
  }
  // A part sets its own spheres; its ghosts take their owners' radii, and — the
  // members of a body having moved with its size — their places.
  if (exchange_) {
    exchange_->update_ghost_radii(*this);
    if (!clumps.templates.empty()) exchange_->update_ghosts(*this);
    r_max = exchange_->max(r_max);
  }
  if (!prepared_) return;
  // The rebuild rule's growth: this part's largest; the rule is decided on every
  // part and or-ed (DomainExchange::agree_rebuild), which is the rule on the largest.
  radius_growth_ += growth;
  // A mesh's grid has cells of 2·R_max + skin: built again for larger spheres.
  if (r_max > wall_grid_radius_) build_wall_grids();
}

std::size_t World::remove_spheres(const std::vector<std::uint8_t>& remove) {
  if (exchange_) throw InputError("spheres cannot yet be removed from a specimen decomposed between processes");
  // A clump goes as one: all its members or none.
  for (std::size_t b = 0; b < clumps.size(); ++b) {
    const std::uint32_t first = clumps.member_start[b];
    for (std::uint32_t k = first + 1; k < clumps.member_start[b + 1]; ++k)
      if ((remove[clumps.member[k]] != 0) != (remove[clumps.member[first]] != 0))
        throw InputError(
            fmt::format("remove_spheres: clump {} loses some of its members (sphere {} but not sphere {} "
                        "or the other way round); a clump is removed with all its members",
                        b, clumps.member[first], clumps.member[k]));
  }
  std::vector<std::uint32_t> new_index(particles.size(), kRemovedSphere);
  std::vector<std::uint32_t> kept;
  for (std::uint32_t s = 0; s < particles.size(); ++s)
    if (remove[s] == 0) {
      new_index[s] = static_cast<std::uint32_t>(kept.size());
      kept.push_back(s);
    }
  const std::size_t removed = particles.size() - kept.size();
  if (removed == 0) return 0;
  particles.permute(kept);
  clumps.remove_spheres(new_index, kept);
  if (prepared_) renumber_contacts(new_index);
  return removed;
}

void World::replace_rows(ParticleStore spheres, PairTable pair_rows, WallContactTable wall_rows,
                         std::vector<Vec3> position_at_rebuild) {
  if (!prepared_) throw InputError("the rows of a World are replaced only once it is prepared");
  const std::size_t n = spheres.size();
  if (!rebuild_needed_ && position_at_rebuild.size() != n)
    throw InputError("replace_rows: the places at the last rebuild are not one per sphere");
  particles = std::move(spheres);
  pairs = std::move(pair_rows);
  wall_contacts = std::move(wall_rows);
  position_at_rebuild_ = std::move(position_at_rebuild);
  pairs.set_domain(domain);
  pairs.index_spheres(n);
  wall_contacts.index_spheres(n);
  balance_ = TeamBalance{};  // the split of the team's work starts over for the new rows
}

void World::validate() const {
  if (materials.empty()) throw InputError("the world has no material");
  for (const Material& m : materials) {
    const std::string where = "material '" + m.name + "': ";
    if (!(m.density > 0.0)) throw InputError(where + "density must be positive");
    if (!(m.contact_modulus > 0.0)) throw InputError(where + "contact modulus E_c must be positive");
    if (!(m.stiffness_ratio > 0.0)) throw InputError(where + "stiffness ratio ν_c must be positive");
    if (!(m.friction_angle >= 0.0 && m.friction_angle < from_degrees(90.0)))
      throw InputError(where + "friction angle must lie in [0°, 90°)");
    if (m.rolling && !(m.rolling_stiffness >= 0.0 && m.rolling_limit >= 0.0))
      throw InputError(where + "rolling coefficients β and η must not be negative");
  }
  for (const Wall& w : walls) {
    const std::string where = "wall '" + w.name + "': ";
    if (!(w.surface.friction_angle >= 0.0 && w.surface.friction_angle < from_degrees(90.0)))
      throw InputError(where + "friction angle must lie in [0°, 90°)");
    if (!w.surface.infinite_radius && !(w.surface.radius_ratio > 0.0))
      throw InputError(where + "radius ratio k must be positive");
  }
  if (!(settings.local_damping >= 0.0 && settings.local_damping < 1.0))
    throw InputError("local damping α_d must lie in [0, 1)");
  if (settings.time_step < 0.0) throw InputError("time step must not be negative");
  if (!(settings.time_step_safety > 0.0 && settings.time_step_safety <= 1.0))
    throw InputError("time step safety factor must lie in (0, 1]");
  for (int k = 0; k < 3; ++k)
    if (domain.periodic[k] && !(domain.upper[k] > domain.lower[k]))
      throw InputError("a periodic axis needs upper > lower bound of the domain");
}

void World::build_laws() {
  const std::size_t nm = materials.size();
  pair_laws_.clear();
  for (std::size_t a = 0; a < nm; ++a)
    for (std::size_t b = 0; b < nm; ++b) pair_laws_.push_back(make_pair_law(materials[a], materials[b]));
  uniform_pair_law_ = nm == 1;
  wall_laws_.clear();
  for (std::size_t m = 0; m < nm; ++m)
    for (const Wall& w : walls) wall_laws_.push_back(make_wall_law(materials[m], w.surface));
}

void World::build_wall_grids(double for_radius) {
  double r_max = particles.size() ? *std::max_element(particles.radius.begin(), particles.radius.end()) : 0.0;
  if (for_radius >= 0.0) r_max = for_radius;
  // Every part of a decomposed specimen builds the whole specimen's grids: the cells
  // decide the order in which a sphere's triangles are found, and with it the slots.
  if (exchange_) r_max = exchange_->max(r_max);
  wall_grid_radius_ = r_max;
  for (Wall& w : walls)
    if (auto* mesh = std::get_if<MeshShape>(&w.shape))
      mesh->grid = MeshGrid(mesh->mesh, std::max(2.0 * r_max + skin_, 1e-12));
}

void World::update_materials() {
  validate();
  build_laws();
}

double World::automatic_skin() const {
  const double r_mean = particles.size()
                            ? std::accumulate(particles.radius.begin(), particles.radius.end(), 0.0) / particles.size()
                            : 0.0;
  return kSkinOfMeanRadius * r_mean;
}

void World::prepare() {
  validate();
  build_laws();
  skin_ = settings.skin > 0.0 ? settings.skin : automatic_skin();
  build_wall_grids();
#ifdef _OPENMP
  if (settings.threads > 0) omp_set_num_threads(settings.threads);
#endif
  prepared_ = true;
  rebuild_needed_ = true;
  check_sizes();
  rebuild_neighbors();
  check_first_overlaps();
  update_time_step();
}

// SI units everywhere: a radius below a nanometre is no grain but a size in another
// unit or a typing slip, and would be blamed on the time step a few steps later.
void World::check_sizes() const {
  constexpr double kSmallestRadius = 1e-9;  // m
  for (std::size_t i = 0; i < particles.size(); ++i)
    if (!(particles.radius[i] >= kSmallestRadius && std::isfinite(particles.radius[i])))
      throw InputError(
          fmt::format("sphere {} has a radius of {:.3g} m: radii are in metres, from 1 nm up "
                      "(a grain of 0.5 mm is 0.5e-3)",
                      i, particles.radius[i]));
}

// Spheres placed on top of each other have no contact normal (the first step's
// forces are not numbers) or are past the blow-up guard before they move: said here,
// naming them, rather than as a numerical failure of the step.
void World::check_first_overlaps() const {
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const std::uint32_t a = pairs.first[p], b = pairs.second[p];
    const double ra = particles.radius[a], rb = particles.radius[b];
    const double distance = norm(particles.position[b] + pairs.shift(p) - particles.position[a]);
    const Vec3 x = particles.position[a];
    if (distance <= 1e-9 * (ra + rb))
      throw InputError(fmt::format(
          "spheres {} and {} have the same centre ({:.6g}, {:.6g}, {:.6g}) m: place them apart", a, b, x.x, x.y, x.z));
    const double overlap = (ra + rb - distance) / std::min(ra, rb);
    if (overlap > settings.max_overlap_fraction)
      throw InputError(fmt::format(
          "spheres {} and {} overlap by {:.0f} % of the smaller radius before the first step (centres {:.3g} m "
          "apart, radii {:.3g} and {:.3g} m); the run stops above {:.0f} % (max_overlap_fraction): place them apart",
          a, b, 100.0 * overlap, distance, ra, rb, 100.0 * settings.max_overlap_fraction));
  }
}

void World::rebuild_neighbors() {
  // Wrapping changes a position by a whole period; the pair table stores the image
  // shift found now, and the displacement field (unwrapped) is untouched.
  if (domain.any_periodic()) {
    for (Vec3& p : particles.position) p = domain.wrapped(p);
    if (!clumps.empty()) clumps.after_wrap(particles, domain);
  }
  // A part of a decomposed specimen: its spheres and their histories are now those
  // of its slab and the ghosts around it.
  if (exchange_) exchange_->redistribute(*this);
  const std::size_t n = particles.size();
  pairs.set_domain(domain);
  // This step's force pass rewrites every force row: freed before the search, they
  // leave room for its lists and cells (at 10⁶ spheres 40 % of their size) instead
  // of those adding to the whole table.
  pairs.drop_forces();
  std::vector<NeighborPair> found_pairs = find_neighbors_grid(particles.position, particles.radius, skin_, domain);
  // Members of one body are never a pair: the body holds them.
  if (!clumps.empty())
    std::erase_if(found_pairs, [&](const NeighborPair& p) { return clumps.same_body(p.first, p.second); });
  if (exchange_)
    std::erase_if(found_pairs, [&](const NeighborPair& p) { return !exchange_->keeps_pair(p.first, p.second); });
  pairs.rebuild(std::move(found_pairs), n);

  std::vector<WallCandidate> candidates;
  std::vector<std::uint32_t> found;
  for (std::uint32_t i = 0; i < n; ++i) {
    if (exchange_ && !exchange_->owns(i)) continue;  // a ghost's walls are its owner's
    const Vec3 x = particles.position[i];
    const double reach = particles.radius[i] + skin_;
    for (std::uint32_t w = 0; w < walls.size(); ++w) {
      const Wall& wall = walls[w];
      if (const auto* plane = std::get_if<PlaneShape>(&wall.shape)) {
        const Vec3 rel = x - (plane->point + wall.translation);
        if (dot(rel, plane->normal) >= reach) continue;
        if (plane->bounded && (std::abs(dot(rel, plane->axis_u)) > plane->half_u + reach ||
                               std::abs(dot(rel, plane->axis_v)) > plane->half_v + reach))
          continue;
        candidates.push_back({i, w, {}, 1});
      } else {
        const auto& mesh = std::get<MeshShape>(wall.shape);
        found.clear();
        mesh.grid.query(x - wall.translation, reach, found);
        if (found.empty()) continue;
        candidates.push_back({i, w, found, kMeshSlots});
      }
    }
  }
  wall_contacts.rebuild(candidates, n);

  position_at_rebuild_ = particles.position;
  wall_translation_at_rebuild_.resize(walls.size());
  for (std::size_t w = 0; w < walls.size(); ++w) wall_translation_at_rebuild_[w] = walls[w].translation;
  max_sphere_drift2_ = 0.0;
  radius_growth_ = 0.0;
  rebuild_needed_ = false;
  ++rebuilds_;
}

void World::update_time_step() {
  if (settings.time_step > 0.0) {
    dt_ = settings.time_step;
    // Still estimated, to report dt as a fraction of it, and to refuse a step beyond
    // the stability bound: the highest frequency of a sphere on springs of total
    // stiffness ΣK is at most √(2ΣK/m) (Gershgorin), and leapfrog is stable for
    // ω·dt < 2, so dt < √2·√(m/ΣK) always holds the grains together; beyond it a
    // blow-up may follow (the automatic step uses a safety factor ≤ 1 instead).
    critical_dt_ = estimate_critical_time_step(*this);
    const double bound = std::sqrt(2.0) * critical_dt_;
    if (dt_ > bound)
      throw NumericalError(
          fmt::format("step {}: the fixed time step {:.3g} s exceeds the stability bound "
                      "√2·√(m/ΣK) = {:.3g} s of the critical-step estimate; the time step is too "
                      "large (time.time_step = 0 selects the automatic step)",
                      steps_, dt_, bound));
    return;
  }
  critical_dt_ = estimate_critical_time_step(*this);
  dt_ = settings.time_step_safety * critical_dt_;
}

void World::step() {
  if (!prepared_) prepare();
  // Stage 1: neighbours. Spheres and walls each moved less than half the skin since the
  // last rebuild, so no pair within reach can have been missed.
  // Spheres that grew (set_radii) reach further by their growth as well.
  bool rebuild =
      rebuild_needed_ || (radius_growth_ > 0.0 ? 2.0 * (std::sqrt(max_sphere_drift2_) + radius_growth_) > skin_
                                               : 4.0 * max_sphere_drift2_ > skin_ * skin_);
  for (std::size_t w = 0; w < walls.size() && !rebuild; ++w)
    rebuild = 4.0 * norm2(walls[w].translation - wall_translation_at_rebuild_[w]) > skin_ * skin_;
  if (exchange_) rebuild = exchange_->agree_rebuild(rebuild);
  if (rebuild) rebuild_neighbors();
  if (steps_ > 0 && steps_ % settings.time_step_interval == 0) update_time_step();

  // Stages 2, 3 and 5 for the spheres and the walls' sums; then the walls'
  // controllers and motion.
  if (exchange_) {
    // A part's bodies are those it owns, with all their members (their forces
    // complete here); the drift is taken after the ghosts took their owners' places.
    const auto start = std::chrono::steady_clock::now();
    if (!clumps.empty()) clumps.keep_member_states(particles, member_states_);
    advance_spheres();
    if (!clumps.empty())
      clumps.advance(particles, member_states_, dt_, settings.local_damping, settings.gravity, position_at_rebuild_);
    exchange_->add_work(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    exchange_after_motion();
  } else {
    if (!clumps.empty()) clumps.keep_member_states(particles, member_states_);
    advance_spheres();
    // The bodies from their members' forces, the members put back where they are. The
    // integration's drift counted the members where it moved them as free spheres
    // (their own mass under their share of the body's forces), places they never
    // occupy; the drift that decides the next rebuild is the members' where their
    // bodies put them and the free spheres' own.
    if (!clumps.empty()) {
      const double members = clumps.advance(particles, member_states_, dt_, settings.local_damping, settings.gravity,
                                            position_at_rebuild_);
      max_sphere_drift2_ = std::max(members, free_sphere_drift2());
    }
  }
  for (auto& control : controllers) control(*this);
  for (Wall& w : walls) w.translation += dt_ * w.velocity;
  time_ += dt_;
  ++steps_;
}

void World::exchange_after_motion() {
  exchange_->update_ghosts(*this);
  // The integration's drift counted the ghosts, moved by the part of their forces
  // this part sees; with their owners' positions the largest drift over every part is
  // the whole specimen's, and so is the decision to rebuild.
  double drift2 = 0.0;
  for (std::size_t i = 0; i < particles.size(); ++i)
    drift2 = std::max(drift2, norm2(particles.position[i] - position_at_rebuild_[i]));
  max_sphere_drift2_ = exchange_->max(drift2);
  exchange_->sum_walls(*this);
}

void World::throw_integration_failure(const IntegrationResult& r) const {
  if (r.first_invalid != static_cast<std::size_t>(-1))
    throw NumericalError(
        fmt::format("step {}: sphere {} has a position or velocity that is not finite; the time "
                    "step ({:.3g} s) is probably too large for the contact stiffness",
                    steps_, r.first_invalid, dt_));
  const std::size_t i = r.first_too_fast;
  const double speed = norm(particles.velocity[i]);
  throw NumericalError(
      fmt::format("step {}: sphere {} (id {}) moved {:.3g} of its radius in one step (speed {:.3g} "
                  "m/s): the simulation is unstable; the time step ({:.3g} s, critical estimate "
                  "{:.3g} s) is probably too large",
                  steps_, i, particles.id[i], speed * dt_ / particles.radius[i], speed, dt_, critical_dt_));
}

void World::run(std::uint64_t steps) {
  for (std::uint64_t k = 0; k < steps; ++k) step();
}

double World::kinetic_energy() const {
  double e = clumps.kinetic_energy();
  for (std::size_t i = 0; i < particles.size(); ++i) {
    if (!clumps.body_of.empty() && clumps.body_of[i] != Clumps::kNoBody) continue;  // counted with its body
    e += 0.5 * particles.mass[i] * norm2(particles.velocity[i]) +
         0.5 / particles.inverse_inertia[i] * norm2(particles.angular_velocity[i]);
  }
  return e;
}

std::uint64_t World::state_hash() const {
  std::uint64_t h = kFnvOffsetBasis;
  fnv1a_bytes(h, particles.position.data(), particles.position.size() * sizeof(Vec3));
  fnv1a_bytes(h, particles.velocity.data(), particles.velocity.size() * sizeof(Vec3));
  fnv1a_bytes(h, particles.angular_velocity.data(), particles.angular_velocity.size() * sizeof(Vec3));
  fnv1a_bytes(h, particles.rotation.data(), particles.rotation.size() * sizeof(Vec3));
  for (const Wall& w : walls) {
    fnv1a_bytes(h, &w.translation, sizeof(Vec3));
    fnv1a_bytes(h, &w.force, sizeof(Vec3));
  }
  // The bodies' rotational state, which their members' arrays do not fix alone.
  fnv1a_bytes(h, clumps.angular_momentum.data(), clumps.angular_momentum.size() * sizeof(Vec3));
  fnv1a_bytes(h, clumps.orientation.data(), clumps.orientation.size() * sizeof(Quaternion));
  return h;
}

}  // namespace sandwall
