#include "sandwall/scenarios/own_loading.hpp"

#include <fmt/core.h>

#include <cctype>
#include <filesystem>

#include "sandwall/core/error.hpp"
#include "sandwall/core/version.hpp"
#include "sandwall/io/checkpoint.hpp"
#include "sandwall/scenarios/lab_test_registry.hpp"
#include "sandwall/scenarios/saved_state.hpp"

namespace sandwall {
namespace {

const CheckpointFiles kOwnCheckpoint{"own_loading.json", "own_loading-state-"};
constexpr const char* kDeclaration = "own_test.json";

bool is_identifier(const std::string& s, bool dashes) {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  for (const char c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && !(dashes && c == '-')) return false;
  return true;
}

void check_declaration(const std::string& name, const std::vector<OwnColumn>& columns) {
  if (!is_identifier(name, true))
    throw InputError("own test '" + name + "': a name of letters, digits, '_' and '-', not starting with a digit");
  if (columns.empty()) throw InputError("own test '" + name + "': declare at least one column");
  for (std::size_t i = 0; i < columns.size(); ++i) {
    const OwnColumn& c = columns[i];
    if (!is_identifier(c.name, false))
      throw InputError("own test '" + name + "': column '" + c.name +
                       "' is not a name of letters, digits and '_' (the unit suffixed: 'sigma_v_Pa')");
    if (c.name == "step" || c.name == "time_s")
      throw InputError("own test '" + name + "': column '" + c.name + "' is written by sandwall, first in every row");
    if (c.unit.empty()) throw InputError("own test '" + name + "': column '" + c.name + "' has no unit ('-' for none)");
    for (std::size_t j = 0; j < i; ++j)
      if (columns[j].name == c.name) throw InputError("own test '" + name + "': column '" + c.name + "' twice");
  }
}

nlohmann::json declaration(const std::string& name, const std::string& base, const std::vector<OwnColumn>& columns) {
  nlohmann::json cols = nlohmann::json::array();
  for (const OwnColumn& c : columns) cols.push_back({{"name", c.name}, {"unit", c.unit}, {"meaning", c.meaning}});
  return {{"own_test", name},
          {"test", base},
          {"columns", cols},
          {"sandwall_version", fmt::format("{} (commit {})", kVersion, kCommit)}};
}

// The directory's loading must be this one: its name, base test and columns (names
// and units; a changed meaning is only words).
void check_same(const nlohmann::json& stored, const nlohmann::json& now, const std::string& path) {
  if (stored.value("own_test", "") != now["own_test"])
    throw InputError(fmt::format("{}: holds the test '{}', not '{}'; choose another output, or overwrite it", path,
                                 stored.value("own_test", ""), now["own_test"].get<std::string>()));
  if (stored.value("test", "") != now["test"])
    throw InputError(fmt::format("{}: '{}' was built on the {} test's specimen, this configuration is a {} test", path,
                                 now["own_test"].get<std::string>(), stored.value("test", ""),
                                 now["test"].get<std::string>()));
  auto names = [](const nlohmann::json& d) {
    std::string s;
    for (const auto& c : d.at("columns"))
      s += (s.empty() ? "" : ", ") + c.value("name", "") + " [" + c.value("unit", "") + "]";
    return s;
  };
  if (names(stored) != names(now))
    throw InputError(
        fmt::format("{}: its series has the columns {}; this loading declares {}", path, names(stored), names(now)));
}

}  // namespace

OwnLoading::OwnLoading(const std::function<Config()>& configure, std::string name, std::vector<OwnColumn> columns,
                       const LabTestOptions& options)
    : name_(std::move(name)), columns_(std::move(columns)) {
  check_declaration(name_, columns_);
  Config probe = configure();
  const LabTestKind& kind = find_lab_test(probe);
  base_ = kind.name;
  const std::string dir = kind.check(probe);
  const std::string declared = dir + "/" + kDeclaration;
  const nlohmann::json own = declaration(name_, base_, columns_);
  Config config = configure();
  if (std::filesystem::exists(declared) && !options.overwrite) {
    check_same(read_json(declared), own, declared);
    if (std::filesystem::exists(dir + "/summary.json"))
      throw InputError(dir + ": the test '" + name_ +
                       "' has finished here (summary.json); pass overwrite=True to run it again, or choose another "
                       "output");
    LabTestOptions resumed = options;
    resumed.reuse_specimen = true;  // the specimen it saved, where the preparation got that far
    test_ = kind.open(config, resumed, dir, {});
  } else {
    test_ = kind.open(config, options, {}, {});
    test_->directory().write_json(kDeclaration, own);
  }
}

std::string OwnLoading::header() const {
  std::string line = "step,time_s";
  for (const OwnColumn& c : columns_) line += "," + c.name;
  return line;
}

void OwnLoading::require(bool prepared, const std::string& call) const {
  if (finished_) throw InputError("own test '" + name_ + "': " + call + " after finish()");
  if (closed_) throw InputError("own test '" + name_ + "': " + call + " after close()");
  if (prepared && !prepared_) throw InputError("own test '" + name_ + "': " + call + " before prepare()");
  if (!prepared && prepared_) throw InputError("own test '" + name_ + "': prepare() once, before anything else");
}

void OwnLoading::prepare() {
  require(false, "prepare()");
  for (std::string stage = test_->next_stage(); stage == "place" || stage == "compact" || stage == "consolidate";
       stage = test_->next_stage())
    test_->run_stage(stage);
  if (test_->next_stage() != "shear")
    throw InputError(test_->run_directory() + ": the " + base_ + " test there is past its preparation (next stage '" +
                     test_->next_stage() + "'); a loading of your own starts from the prepared specimen");
  const RunDirectory& dir = test_->directory();
  World& world = test_->world();
  const std::optional<nlohmann::json> driver = read_checkpoint(dir, kOwnCheckpoint);
  if (driver) {
    if (driver->value("own_test", "") != name_)
      throw InputError(dir.file("checkpoint/" + kOwnCheckpoint.driver) + ": a checkpoint of '" +
                       driver->value("own_test", "") + "', not of '" + name_ + "'");
    check_resumed_state(dir.path(), "the checkpoint", load_checkpoint_state(dir, *driver, world), test_->state_note());
    series_.emplace(resume_series(dir.file("series.csv"), *driver, header()));
    state_ = driver->value("state", nlohmann::json());
    records_ = driver->value("records", std::size_t{0});
    wall_before_ = driver->value("wall_s", 0.0);
    step0_ = driver->value("step0", world.step_count());
    resumed_ = true;
    log(fmt::format("{}: resumed from its checkpoint at step {} ({} records)", name_, world.step_count(), records_));
  } else {
    series_.emplace(dir.file("series.csv"), header());
    step0_ = world.step_count();
    log(fmt::format("{}: a loading of your own on the {} test's specimen, from step {}", name_, base_, step0_));
  }
  prepared_ = true;
  start_ = std::chrono::steady_clock::now();
}

void OwnLoading::record(const std::vector<double>& values) {
  require(true, "record()");
  if (values.size() != columns_.size())
    throw InputError(fmt::format("own test '{}': record() of {} values; its columns are {}", name_, values.size(),
                                 header().substr(std::string("step,time_s,").size())));
  const World& world = test_->world();
  std::string line = fmt::format("{},{:.17g}", world.step_count(), world.time());
  for (const double v : values) line += fmt::format(",{:.17g}", v);
  series_->row(line);
  ++records_;
}

void OwnLoading::checkpoint(const nlohmann::json& state) {
  require(true, "checkpoint()");
  const double wall = wall_before_ + std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  nlohmann::json driver{
      {"own_test", name_}, {"state", state}, {"records", records_}, {"wall_s", wall}, {"step0", step0_}};
  write_checkpoint(test_->directory(), test_->world(), std::move(driver), series_->mark(), test_->state_note(),
                   kOwnCheckpoint);
  state_ = state;
}

void OwnLoading::finish(const nlohmann::json& results) {
  require(true, "finish()");
  if (!results.is_null() && !results.is_object())
    throw InputError("own test '" + name_ + "': finish() takes the results as a dict");
  const World& world = test_->world();
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(world.state_hash()));
  const double wall = wall_before_ + std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  nlohmann::json summary{{"scenario", name_},
                         {"test", base_},
                         {"sandwall_version", fmt::format("{} (commit {})", kVersion, kCommit)},
                         {"spheres", world.particles.size()},
                         {"loading_steps", world.step_count() - step0_},
                         {"loading_wall_s", wall},
                         {"records", records_},
                         {"state_hash", hash}};
  if (results.is_object())
    for (const auto& [key, value] : results.items()) {
      if (summary.contains(key))
        throw InputError("own test '" + name_ + "': finish() result '" + key +
                         "' is a field sandwall writes (scenario, test, sandwall_version, spheres, loading_steps, "
                         "loading_wall_s, records, state_hash)");
      summary[key] = value;
    }
  series_.reset();  // closed before the summary says the run is complete
  remove_checkpoint(test_->directory(), kOwnCheckpoint);
  test_->directory().write_json("summary.json", summary);
  finished_ = true;
  log(fmt::format("{}: finished, {} records, {} steps, {:.1f} s", name_, records_, world.step_count() - step0_, wall));
  close();
}

void OwnLoading::close() {
  if (closed_) return;
  series_.reset();
  test_->close_directory();
  closed_ = true;
}

void OwnLoading::log(const std::string& line) const { test_->directory().log(line); }

}  // namespace sandwall
