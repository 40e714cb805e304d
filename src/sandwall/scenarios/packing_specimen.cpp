#include "sandwall/scenarios/packing_specimen.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <filesystem>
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

}  // namespace

std::optional<PackingSpecimen> read_packing_specimen(Config& c, bool shear_box) {
  const std::string path = c.path("specimen.packing");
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
  s.consolidate = c.boolean("specimen.packing_consolidate", true);
  s.max_overlap = c.real("specimen.packing_max_overlap", s.max_overlap, Bounds::closed(0.0, 0.5),
                         "of the smaller radius, between grains or a grain and a wall");
  if (shear_box) {
    s.lift = c.boolean("specimen.packing_lift", false);
    s.drop_outside = c.boolean("specimen.packing_drop_outside", false);
  } else {
    if (c.has("specimen.packing_lift"))
      c.fail("specimen.packing_lift", "applies to the wall shear box only (the cube has no grooves to clear)");
    if (c.has("specimen.packing_drop_outside"))
      c.fail("specimen.packing_drop_outside", "applies to the wall shear box only (the cube is the packing's box)");
  }
  s.packing = read_packing(path);
  std::vector<double> d(s.packing.radii.size());
  for (std::size_t i = 0; i < d.size(); ++i) d[i] = 2.0 * s.packing.radii[i];
  std::sort(d.begin(), d.end());
  const std::size_t n = d.size();
  const double median = n % 2 == 1 ? d[n / 2] : 0.5 * (d[n / 2 - 1] + d[n / 2]);
  s.d50_source = c.has("specimen.packing_d50") ? "specimen.packing_d50"
                 : s.packing.d50 > 0.0         ? "the file's '# d50' line"
                                               : "the grains' median diameter by number; set specimen.packing_d50 "
                                                 "for a nominal one";
  s.d50 = c.real("specimen.packing_d50", s.packing.d50 > 0.0 ? s.packing.d50 : median, Bounds::positive(),
                 "m, the size unit (default: the file's '# d50' line, or the grains' median diameter)");
  s.d_max = d.back();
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
