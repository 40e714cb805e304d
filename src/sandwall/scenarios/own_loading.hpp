// OwnLoading: a loading of the user's own — written in Python — on the specimen a lab
// test prepares, kept as the built-in loadings keep theirs (docs/python.md "Your own
// test"). The test's stages place, compact and consolidate prepare the specimen (on
// a rerun they take up the preparation's checkpoint or load the specimen they saved);
// its own loading and summary never run. In the test's run directory:
//   own_test.json   the loading's name, its declared columns with their units, the
//                   test whose specimen it loads;
//   series.csv      step, time_s, then the declared columns, one row a record;
//   checkpoint/own_loading.json, own_loading-state-*.bin
//                   its checkpoint (checkpoint.hpp): the World, the series' length and
//                   the loading's own state, written when the loading asks;
//   summary.json    at the end: the loading's name, the common fields of a test and
//                   the loading's own results.
// Opened again on the same directory, the loading resumes: the specimen and the last
// checkpoint loaded, the series cut back to it, the stored state handed back; the
// rows and the bits from there on are those of a run never stopped, where the loading
// repeats what it did after that checkpoint.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "sandwall/io/config.hpp"
#include "sandwall/io/run_directory.hpp"
#include "sandwall/scenarios/lab_test.hpp"

namespace sandwall {

// A column of the loading's series.csv: its name (the unit suffixed, as the built-in
// series name theirs: "sigma_v_Pa"), its unit and a line of meaning.
struct OwnColumn {
  std::string name, unit, meaning;
};

class OwnLoading {
 public:
  // The loading `name` on the specimen of the test `configure()` describes (called
  // twice: once to find the run directory, once to open the test). A fresh run where
  // the directory holds no loading of this name (a directory holding anything else is
  // refused unless options.overwrite), else a resume of it; a finished one is refused
  // unless options.overwrite. InputError for a name or columns that are not
  // identifiers, or that differ from the directory's own_test.json.
  OwnLoading(const std::function<Config()>& configure, std::string name, std::vector<OwnColumn> columns,
             const LabTestOptions& options);

  LabTest& test() { return *test_; }
  const LabTest& test() const { return *test_; }
  World& world() { return test_->world(); }
  const std::string& name() const { return name_; }
  const std::vector<OwnColumn>& columns() const { return columns_; }
  const std::string& base_test() const { return base_; }
  const std::string& run_directory() const { return test_->run_directory(); }
  // Whether prepare() took up a checkpoint of the loading.
  bool resumed() const { return resumed_; }
  // The loading's state the checkpoint stored (null before prepare() or without one).
  const nlohmann::json& state() const { return state_; }
  std::size_t records() const { return records_; }

  // The test's preparation stages still due, then the loading's checkpoint if there
  // is one. Once, before anything else.
  void prepare();
  // A row of series.csv: the World's step and time, then `values` in the declared
  // columns' order (InputError for another count).
  void record(const std::vector<double>& values);
  // A checkpoint now, storing `state` (the loading's own: where it is in its programme).
  void checkpoint(const nlohmann::json& state);
  // The end: `results` (an object; a key of the common fields is an InputError)
  // written into summary.json with the common fields, the checkpoint removed.
  void finish(const nlohmann::json& results);
  // The loading ends here, finished or not: the run directory's lock given up (a
  // rerun in the same process may open it again); nothing more is written.
  void close();
  bool closed() const { return closed_; }
  // A line in log.txt (and on stdout where the test shows its progress).
  void log(const std::string& line) const;

 private:
  std::string name_, base_;
  std::vector<OwnColumn> columns_;
  std::unique_ptr<LabTest> test_;
  std::optional<CsvSeries> series_;
  nlohmann::json state_;
  std::size_t records_ = 0;
  bool resumed_ = false, prepared_ = false, finished_ = false, closed_ = false;
  double wall_before_ = 0.0;  // s, of the loading in the processes before a resume
  std::uint64_t step0_ = 0;   // the World step at which the loading began
  std::chrono::steady_clock::time_point start_;

  std::string header() const;
  void require(bool prepared, const std::string& call) const;
};

}  // namespace sandwall
