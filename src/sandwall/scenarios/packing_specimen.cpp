#include "sandwall/scenarios/packing_specimen.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <vector>

#include "sandwall/contact/neighbor_search.hpp"
#include "sandwall/core/error.hpp"

namespace sandwall {
namespace {

// Keys that describe the grains a preparation draws, the box it fills and the
// preparation itself: with a packing they would be silently unused.
const char* const kPreparationKeys[] = {
    "grains.distribution",
    "grains.d_min",
    "grains.d_max",
    "grains.diameters",
    "grains.passing",
    "grains.count",
    "box.length_d50",
    "box.width_d50",
    "box.height_d50",
    "specimen.load",
    "specimen.target_void_ratio",
    "specimen.void_ratio_tolerance",
    "specimen.compaction_friction_deg",
    "specimen.max_iterations",
    "specimen.local_damping",
    "specimen.placement",
    "specimen.placement_solid_fraction",
    "specimen.growth_steps",
    "specimen.growth_top_wall",
    "specimen.growth_void_ratio",
    "specimen.growth_max_overlap",
};

using K = ConfigKey;
const K kPacking = K::path_key("specimen.packing",
                               "start from a packing file instead of preparing: the peers' `# box` format or YADE's "
                               "`export.text` (see \"Packings in and out\"); recorded absolute, as `load`");
const K kConsolidate = K::boolean_key("specimen.packing_consolidate", true,
                                      "settle the packing at the test's stress with the test friction before the "
                                      "test; false: test it as it is");
const K kMaxOverlap =
    K::real_key("specimen.packing_max_overlap", PackingSpecimen{}.max_overlap, Bounds::closed(0.0, 0.5), "-",
                "of the smaller radius: a packing whose grains overlap each other or a wall more deeply is refused "
                "(grains at rest at 100 kPa with Table 1's contacts overlap each other by up to 0.02 and a groove "
                "wall, wedged in a valley, by 0.07; at 500 kPa up to 0.2)");
const K kD50 = K::real_key("specimen.packing_d50", 0.0, Bounds::positive(), "m",
                           "the size unit of a test from a packing: the grooves (R_n·d50, s_g) and the analysis are "
                           "sized in it, and I sets the rate with it")
                   .shown("the file's `# d50` line, else the grains' median diameter by number");
const K kLift = K::boolean_key("specimen.packing_lift", false,
                               "wall shear only: raise the packing by the least height at which every grain clears "
                               "the groove profile (a packing made on a flat floor)");
const K kDropOutside =
    K::boolean_key("specimen.packing_drop_outside", false,
                   "wall shear only: leave out (and count in the log) the grains that reach through a side wall or "
                   "the top of the box by more than `packing_max_overlap`, instead of refusing the packing — YADE's "
                   "box lets grains into the gap under its side walls");

}  // namespace

std::vector<const ConfigKey*> packing_keys() {
  return {&kPacking, &kConsolidate, &kMaxOverlap, &kD50, &kLift, &kDropOutside};
}

std::optional<PackingSpecimen> read_packing_specimen(Config& c, bool shear_box) {
  const std::string path = read_path(c, kPacking);
  if (path.empty()) {
    for (const char* key : {"specimen.packing_consolidate", "specimen.packing_max_overlap", "specimen.packing_lift",
                            "specimen.packing_d50", "specimen.packing_drop_outside"})
      if (c.has(key)) c.fail(key, "applies to a specimen from a packing file: set specimen.packing");
    return std::nullopt;
  }
  for (const char* key : kPreparationKeys)
    if (c.has(key))
      c.fail(key,
             "the packing of specimen.packing holds the grains and sets the box; drop this key "
             "(docs/configuration.md \"Packings in and out\")");
  if (!std::filesystem::is_regular_file(path))
    c.fail("specimen.packing", "'" + path + "' is not a file (a packing: '# box' or YADE's '#format x_y_z_r')");
  PackingSpecimen s;
  s.consolidate = read_flag(c, kConsolidate);
  s.max_overlap = read_key(c, kMaxOverlap);
  if (shear_box) {
    s.lift = read_flag(c, kLift);
    s.drop_outside = read_flag(c, kDropOutside);
  } else {
    if (c.has("specimen.packing_lift"))
      c.fail("specimen.packing_lift", "applies to the wall shear box only (the cube has no grooves to clear)");
    if (c.has("specimen.packing_drop_outside"))
      c.fail("specimen.packing_drop_outside", "applies to the wall shear box only (the cube is the packing's box)");
  }
  s.packing = read_packing(path);
  // A grain's diameter: a sphere's, a clump's equivalent-volume one (its union exact
  // where its members overlap two at a time, else integrated coarsely, to 1e-4: a
  // median and a largest size need no more); the largest grain's extent is its
  // bounding sphere's diameter.
  std::vector<double> d;
  double extent = 0.0;
  const Packing& pk = s.packing;
  std::vector<bool> member(pk.radii.size(), false);
  for (const auto& [first, end] : pk.clump_groups()) {
    if (end - first == 1) continue;
    std::vector<ClumpMember> members;
    for (std::size_t i = first; i < end; ++i) {
      members.push_back({pk.centres[i], pk.radii[i]});
      member[i] = true;
    }
    const UnionMassProperties u = union_mass_properties(members, 200);
    d.push_back(std::cbrt(6.0 * u.volume / std::numbers::pi));
    for (const ClumpMember& m : members) extent = std::max(extent, 2.0 * (norm(m.offset - u.centroid) + m.radius));
  }
  for (std::size_t i = 0; i < pk.radii.size(); ++i)
    if (!member[i]) d.push_back(2.0 * pk.radii[i]);
  std::sort(d.begin(), d.end());
  const std::size_t n = d.size();
  const double median = n % 2 == 1 ? d[n / 2] : 0.5 * (d[n / 2 - 1] + d[n / 2]);
  s.d50_source = c.has("specimen.packing_d50") ? "specimen.packing_d50"
                 : s.packing.d50 > 0.0         ? "the file's '# d50' line"
                                               : "the grains' median diameter by number; set specimen.packing_d50 "
                                                 "for a nominal one";
  s.d50 = read_key(c, kD50, s.packing.d50 > 0.0 ? s.packing.d50 : median);
  s.d_max = std::max(d.back(), extent);
  return s;
}

std::string unread_header_warning(const PackingSpecimen& packing) {
  const std::vector<std::string>& fields = packing.packing.unread_header_fields;
  if (fields.empty()) return {};
  std::string names;
  for (const std::string& f : fields) names += (names.empty() ? "" : ", ") + f;
  return "warning: " + packing.packing.path + ": its header's fields " + names +
         " are not read: the box, the walls and the grooves are this configuration's (docs/configuration.md "
         "\"Packings in and out\")";
}

void check_grain_overlaps(const Packing& p, double max_overlap, const std::array<bool, 3>& periodic) {
  const Domain domain{p.lower, p.upper(), periodic};
  for (const NeighborPair& pair : find_neighbors_grid(p.centres, p.radii, 0.0, domain)) {
    const std::size_t i = pair.first, j = pair.second;
    if (!p.clump.empty() && p.clump[i] == p.clump[j]) continue;  // members of one clump overlap by design
    const double distance = norm(p.centres[j] + domain.image_shift(pair.image) - p.centres[i]);
    const double overlap = p.radii[i] + p.radii[j] - distance;
    const double smaller = std::min(p.radii[i], p.radii[j]);
    if (overlap > max_overlap * smaller)
      throw InputError(
          fmt::format("{}: this grain overlaps the one of {} by {:.3g} of the smaller radius, more than "
                      "specimen.packing_max_overlap = {:.3g} (a packing of another size, or one not at rest?)",
                      p.where(std::max(i, j)), p.where(std::min(i, j)), overlap / smaller, max_overlap));
  }
}

double add_packing_grains(World& world, const Packing& p, const std::array<bool, 3>& periodic,
                          const std::function<double(double)>& sphere_solid) {
  const auto spheres = [&](std::size_t from, std::size_t to) {
    double v = 0.0;
    for (std::size_t i = from; i < to; ++i) {
      world.add_sphere(p.centres[i], p.radii[i]);
      v += sphere_solid(p.radii[i]);
    }
    return v;
  };
  if (p.clump.empty()) return spheres(0, p.centres.size());
  double solid = 0.0;
  for (const auto& [first, end] : p.clump_groups()) {
    if (end - first == 1) {
      solid += spheres(first, end);
      continue;
    }
    std::vector<ClumpMember> members;
    for (std::size_t i = first; i < end; ++i) {
      Vec3 x = p.centres[i];
      for (int a = 0; a < 3; ++a)
        if (periodic[a]) x[a] -= p.box[a] * std::round((x[a] - p.centres[first][a]) / p.box[a]);
      members.push_back({x, p.radii[i]});
    }
    ClumpTemplate shape;
    try {
      shape = ClumpTemplate::from_members(members);
    } catch (const InputError& e) {
      throw InputError(
          fmt::format("{} to {}: the clump of id {}: {}", p.where(first), p.where(end - 1), p.clump[first], e.what()));
    }
    const Vec3 centroid = shape.centroid;
    const Quaternion orientation = shape.orientation();
    solid += shape.volume;
    world.add_clump(world.add_clump_template(std::move(shape)), centroid, orientation);
  }
  return solid;
}

nlohmann::json compaction_summary(const CompactionResult& compaction, bool from_saved_specimen,
                                  const std::optional<PackingSpecimen>& packing) {
  nlohmann::json j = {{"mu_c_deg", compaction.friction_deg},
                      {"iterations", compaction.iterations},
                      {"void_ratio_after_compaction", compaction.void_ratio},
                      {"from_saved_specimen", from_saved_specimen}};
  if (packing) {
    j["mu_c_deg"] = nullptr;
    j["packing"] = packing->packing.path;
    j["packing_consolidated"] = packing->consolidate;
  }
  return j;
}

}  // namespace sandwall
