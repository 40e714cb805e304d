// A test's series.csv declared once, column by column: the name (its unit suffixed,
// "sigma_n_Pa"), the unit and a line of meaning for the docs, the format of the value
// and how the value is taken from the test's record of a step. The header, every row
// and the docs' column table come from the one declaration; readers find a column by
// its name (series_table.hpp), never by its place.
#pragma once

#include <fmt/core.h>

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace sandwall {

// A column's value: a field of the test's record of a step.
template <class Record>
using SeriesField = std::variant<double Record::*, std::int64_t Record::*, std::uint64_t Record::*>;

template <class Record>
struct SeriesColumn {
  const char* name;     // in the header
  const char* unit;     // "Pa", "-", "m"
  const char* format;   // of the value, "{:.9e}"
  const char* meaning;  // one line
  SeriesField<Record> field;
};

template <class Record>
class SeriesColumns {
 public:
  explicit SeriesColumns(std::vector<SeriesColumn<Record>> columns) : columns_(std::move(columns)) {}

  std::string header() const {
    std::string line;
    for (const SeriesColumn<Record>& c : columns_) {
      if (!line.empty()) line += ',';
      line += c.name;
    }
    return line;
  }

  std::string row(const Record& record) const {
    std::string line;
    for (std::size_t i = 0; i < columns_.size(); ++i) {
      if (i > 0) line += ',';
      const SeriesColumn<Record>& c = columns_[i];
      line += std::visit([&](auto field) { return fmt::format(fmt::runtime(c.format), record.*field); }, c.field);
    }
    return line;
  }

  // The docs' table: | column | unit | meaning |.
  std::string markdown() const {
    std::string table = "| column | unit | meaning |\n|---|---|---|\n";
    for (const SeriesColumn<Record>& c : columns_)
      table += fmt::format("| `{}` | {} | {} |\n", c.name, c.unit, c.meaning);
    return table;
  }

  const std::vector<SeriesColumn<Record>>& columns() const { return columns_; }

 private:
  std::vector<SeriesColumn<Record>> columns_;
};

}  // namespace sandwall
