#include "sandwall/io/packing_file.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numeric>
#include <sstream>
#include <tuple>
#include <vector>

#include "sandwall/core/error.hpp"

namespace sandwall {

Packing read_packing(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the packing file for reading");
  Packing p;
  std::string line;
  long line_no = 0;
  bool have_box = false;
  std::vector<long> lines;  // of each sphere
  while (std::getline(in, line)) {
    ++line_no;
    std::istringstream words(line);
    std::string first;
    if (!(words >> first)) continue;
    if (first[0] == '#') {
      std::string key;
      if (first == "#" ? static_cast<bool>(words >> key) && key == "box" : first == "#box") {
        if (!(words >> p.box.x >> p.box.y >> p.box.z))
          throw input_error_at(path, line_no, "the box header needs three lengths: '# box Lx Ly Lz'");
        if (!(p.box.x > 0.0 && p.box.y > 0.0 && p.box.z > 0.0) || !is_finite(p.box))
          throw input_error_at(path, line_no, "box lengths must be positive finite numbers (m)");
        have_box = true;
      }
      continue;
    }
    std::istringstream values(line);
    double x, y, z, r;
    if (!(values >> x >> y >> z >> r))
      throw input_error_at(path, line_no, "expected four numbers 'x y z r' (m), got '" + line + "'");
    std::string extra;
    if (values >> extra) throw input_error_at(path, line_no, "unexpected text after 'x y z r': '" + extra + "'");
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z) || !std::isfinite(r))
      throw input_error_at(path, line_no, "a value is not a finite number");
    if (!(r > 0.0)) throw input_error_at(path, line_no, fmt::format("radius must be positive, got {:.4g}", r));
    p.centres.push_back({x, y, z});
    p.radii.push_back(r);
    lines.push_back(line_no);
  }
  if (!have_box) throw InputError(path + ": missing the '# box Lx Ly Lz' header");
  if (p.centres.empty()) throw InputError(path + ": the packing holds no spheres");
  // Two spheres at one centre have no contact normal: say so here, not as a
  // numerical failure later.
  std::vector<std::size_t> order(p.centres.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  const auto key = [&](std::size_t i) { return std::tuple(p.centres[i].x, p.centres[i].y, p.centres[i].z); };
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
  for (std::size_t k = 1; k < order.size(); ++k)
    if (key(order[k]) == key(order[k - 1])) {
      const auto [first, second] = std::minmax(lines[order[k]], lines[order[k - 1]]);
      throw input_error_at(
          path, second,
          "a sphere at the same centre as the one of line " + std::to_string(first) + " (a duplicated line?)");
    }
  return p;
}

void write_packing(const std::string& path, const Packing& packing) {
  const std::string tmp = path + ".tmp";
  {
    std::FILE* f = std::fopen(tmp.c_str(), "w");
    if (!f) throw InputError(path + ": cannot open the packing file for writing");
    bool ok = std::fprintf(f, "# box %.9e %.9e %.9e\n", packing.box.x, packing.box.y, packing.box.z) > 0;
    for (std::size_t i = 0; i < packing.centres.size() && ok; ++i)
      ok = std::fprintf(f, "%.9e %.9e %.9e %.9e\n", packing.centres[i].x, packing.centres[i].y, packing.centres[i].z,
                        packing.radii[i]) > 0;
    ok = (std::fclose(f) == 0) && ok;
    if (!ok) {
      std::remove(tmp.c_str());
      throw InputError(path + ": writing the packing failed (disk full or not writable?)");
    }
  }
  // Renamed into place only once complete, so a crash never leaves half a file.
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw InputError(path + ": cannot rename the written packing into place");
}

}  // namespace sandwall
