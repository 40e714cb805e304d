// A series.csv read back, its columns found by name: what the summary of a finished
// run derives its numbers from, so that a resumed run and an uninterrupted one give
// the same digits (series_columns.hpp declares what a test writes).
#pragma once

#include <string>
#include <vector>

namespace sandwall {

class SeriesTable {
 public:
  // An InputError naming the file when it cannot be read or a row is not numbers.
  static SeriesTable read(const std::string& path);

  bool has(const std::string& column) const;
  // The values of `column` down the rows; an InputError naming the file and the
  // columns it has where there is no such column.
  std::vector<double> column(const std::string& name) const;
  std::size_t rows() const { return rows_.size(); }

 private:
  std::string path_;
  std::vector<std::string> names_;
  std::vector<std::vector<double>> rows_;
};

}  // namespace sandwall
