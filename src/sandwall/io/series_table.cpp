#include "sandwall/io/series_table.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "sandwall/core/error.hpp"

namespace sandwall {

SeriesTable SeriesTable::read(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot be read");
  SeriesTable t;
  t.path_ = path;
  std::string line;
  std::getline(in, line);
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');) t.names_.push_back(name);
  for (std::size_t row = 2; std::getline(in, line); ++row) {
    std::vector<double> v;
    std::stringstream cells(line);
    try {
      for (std::string cell; std::getline(cells, cell, ',');) v.push_back(std::stod(cell));
    } catch (const std::logic_error&) {
      throw InputError(fmt::format("{}:{}: a row of the series that is not numbers", path, row));
    }
    if (v.size() != t.names_.size())
      throw InputError(
          fmt::format("{}:{}: {} values under a header of {} columns", path, row, v.size(), t.names_.size()));
    t.rows_.push_back(std::move(v));
  }
  return t;
}

bool SeriesTable::has(const std::string& column) const {
  return std::find(names_.begin(), names_.end(), column) != names_.end();
}

std::vector<double> SeriesTable::column(const std::string& name) const {
  const auto at = std::find(names_.begin(), names_.end(), name);
  if (at == names_.end()) {
    std::string listed;
    for (const std::string& n : names_) listed += (listed.empty() ? "" : ", ") + n;
    throw InputError(fmt::format("{}: no column '{}' (the series has {})", path_, name, listed));
  }
  const auto index = static_cast<std::size_t>(at - names_.begin());
  std::vector<double> values;
  values.reserve(rows_.size());
  for (const std::vector<double>& row : rows_) values.push_back(row[index]);
  return values;
}

}  // namespace sandwall
