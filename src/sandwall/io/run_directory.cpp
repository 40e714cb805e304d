#include "sandwall/io/run_directory.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sandwall/core/error.hpp"
#include "sandwall/core/fnv_hash.hpp"
#include "sandwall/io/output_rank.hpp"

namespace sandwall {

RunDirectory::RunDirectory(std::string path) : path_(std::move(path)) {
  std::error_code ec;
  std::filesystem::create_directories(path_, ec);
  if (ec || !std::filesystem::is_directory(path_))
    throw InputError(path_ + ": cannot create the run directory (" + ec.message() + ")");
}

RunDirectory RunDirectory::existing(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_directory(path, ec))
    throw InputError(path + ": no such run directory" +
                     std::string(std::filesystem::exists(path, ec) ? " (it is a file)" : ""));
  if (!std::filesystem::exists(path + "/config.effective.toml", ec))
    throw InputError(path + ": not a run directory (no config.effective.toml)");
  return RunDirectory(path);
}

void write_file_atomically(const std::string& target, const std::string& text) {
  if (!writes_run_files()) return;
  const std::string tmp = target + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << text;
    out.flush();
    if (!out) {
      std::filesystem::remove(tmp);
      throw IoError(target + ": writing failed (disk full or not writable?)");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, target, ec);
  if (ec) throw IoError(target + ": cannot rename into place (" + ec.message() + ")");
}

const std::vector<std::string> kRunFiles{
    // the run's own
    "config.effective.toml", "log.txt", "series.csv", "cycles.csv", "summary.json", "specimen.state",
    "specimen.state.json", "failure.state", "checkpoint/driver.json", "checkpoint/state-*.bin",
    // a loading of the user's own (own_loading.hpp)
    "own_test.json", "checkpoint/own_loading.json", "checkpoint/own_loading-state-*.bin",
    // snapshots and analysis are labelled peak, end, u_<mm>mm, path_<mm>mm or cycle_<n> (run_outputs.hpp)
    "snapshots/index.json", "snapshots/peak.state", "snapshots/end.state", "snapshots/u_*mm.state",
    "snapshots/path_*mm.state", "snapshots/cycle_*.state", "vtk/spheres_*.vtu", "vtk/contacts_*.vtu", "vtk/walls_*.vtu",
    "vtk/spheres.pvd", "vtk/contacts.pvd", "vtk/walls.pvd",
    // `analyze`
    "analysis/peak.json", "analysis/end.json", "analysis/u_*mm.json", "analysis/path_*mm.json", "analysis/cycle_*.json",
    "analysis/profile_*.csv", "analysis/map_*.csv", "analysis/fabric_*.csv", "analysis/spheres_*.csv",
    "analysis/contacts_*.csv", "analysis/wall_contacts_*.csv", "analysis/wall_load_*.csv",
    // tools/plot/wall_shear.py, triaxial.py and analysis.py
    "plots/wall_shear.png", "plots/triaxial.png", "plots/coordination.png", "plots/profiles_*.png",
    "plots/rotation_map_*.png", "plots/fabric_*.png", "plots/network_*.png", "plots/rotations_*.png",
    "plots/wall_load_*.png", "plots/cycles.png",
    // `export` without --output (specimen_export.hpp)
    "export/*_packing.txt", "export/*_yade.txt", "export/*_lammps-data.data"};

namespace {

// Whether `name` matches `pattern`, whose '*' stands for any run of characters.
bool matches(const std::string& pattern, const std::string& name) {
  std::size_t p = 0, n = 0, star = std::string::npos, resume = 0;
  while (n < name.size()) {
    if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      resume = n;
    } else if (p < pattern.size() && pattern[p] == name[n]) {
      ++p;
      ++n;
    } else if (star != std::string::npos) {
      p = star + 1;
      n = ++resume;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

// Whether the file `relative` (to the run directory) is one a run writes: kRunFiles,
// or a temporary file of one of them being written when the run stopped.
bool written_by_a_run(const std::string& relative) {
  for (const std::string& pattern : kRunFiles)
    if (matches(pattern, relative) || matches(pattern + ".tmp", relative)) return true;
  return false;
}

}  // namespace

void RunDirectory::unlock() { lock_fd_.reset(); }

void RunDirectory::lock(const std::string& command) {
  if (!writes_run_files()) return;  // the writer holds it for the run
  const std::string path = file("run.lock");
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError(path + ": cannot open the run directory's lock (" + std::strerror(errno) + ")");
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    std::string holder;
    char buffer[256] = {};
    if (::pread(fd, buffer, sizeof buffer - 1, 0) > 0) holder = buffer;
    ::close(fd);
    while (!holder.empty() && (holder.back() == '\n' || holder.back() == ' ')) holder.pop_back();
    if (error != EWOULDBLOCK) throw InputError(path + ": cannot lock the run directory (" + std::strerror(error) + ")");
    if (holder.rfind("pid " + std::to_string(::getpid()) + ",", 0) == 0)
      throw InputError(path_ + ": in use by this process (" + holder +
                       "): a test opened on it earlier is still open; in Python close() it (or open it with "
                       "`with`), or choose another run directory");
    throw InputError(path_ + ": in use by another sandwall process (" + (holder.empty() ? "unknown" : holder) +
                     "); wait for it to finish or stop it, or choose another run directory");
  }
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char since[32] = {};
  std::strftime(since, sizeof since, "%Y-%m-%d %H:%M:%S", std::localtime(&now));
  const std::string holder = "pid " + std::to_string(::getpid()) + ", sandwall " + command + ", since " + since + "\n";
  // Without the note the lock still holds; only a second process's message is poorer.
  const bool noted =
      ::ftruncate(fd, 0) == 0 && ::pwrite(fd, holder.data(), holder.size(), 0) == static_cast<ssize_t>(holder.size());
  static_cast<void>(noted);
  lock_fd_ = std::shared_ptr<int>(new int(fd), [](int* f) {
    ::close(*f);
    delete f;
  });
}

std::vector<std::string> RunDirectory::start_fresh(const std::string& effective_config, bool overwrite) const {
  // The writer alone looks: the others would see what it writes meanwhile.
  if (!writes_run_files()) return {};
  std::vector<std::string> present;
  for (const auto& entry : std::filesystem::directory_iterator(path_)) {
    // A run that stopped at an input error leaves only these: no result to keep.
    const std::string name = entry.path().filename().string();
    if (name != "run.lock" && name != "config.effective.toml" && name != "log.txt") present.push_back(name);
  }
  if (!present.empty() && !overwrite) {
    std::sort(present.begin(), present.end());
    std::string listed;
    for (std::size_t k = 0; k < present.size() && k < 4; ++k) listed += (k ? ", " : "") + present[k];
    if (present.size() > 4) listed += ", …";
    throw InputError(path_ + ": the run directory is not empty (" + listed +
                     "); to replace the run in it pass --overwrite (only what a run writes is removed), "
                     "to continue it `sandwall resume " +
                     path_ + "`, or choose another --output");
  }
  std::vector<std::string> kept;
  // The files of the run's own folders and the top level, one level deep as a run
  // writes them; a folder of the run's left empty goes too. Anything else is the user's.
  std::vector<std::filesystem::path> folders;
  for (const auto& entry : std::filesystem::directory_iterator(path_)) {
    const std::string name = entry.path().filename().string();
    if (name == "run.lock") continue;
    if (entry.is_directory() && !entry.is_symlink()) {
      for (const auto& inner : std::filesystem::directory_iterator(entry.path())) {
        const std::string relative = name + "/" + inner.path().filename().string();
        if (!inner.is_directory() && written_by_a_run(relative))
          std::filesystem::remove(inner.path());
        else
          kept.push_back(relative);
      }
      folders.push_back(entry.path());
    } else if (written_by_a_run(name)) {
      std::filesystem::remove(entry.path());
    } else {
      kept.push_back(name);
    }
  }
  for (const auto& folder : folders) {
    const std::string name = folder.filename().string();
    const bool own = std::any_of(kRunFiles.begin(), kRunFiles.end(),
                                 [&](const std::string& pattern) { return pattern.rfind(name + "/", 0) == 0; });
    if (own && std::filesystem::is_empty(folder)) std::filesystem::remove(folder);
  }
  std::sort(kept.begin(), kept.end());
  write_text("config.effective.toml", effective_config);
  return kept;
}

void RunDirectory::write_text(const std::string& name, const std::string& text) const {
  write_file_atomically(file(name), text);
}

void RunDirectory::write_json(const std::string& name, const nlohmann::json& value) const {
  write_text(name, value.dump(2) + "\n");
}

namespace {
std::atomic<bool> g_log_echo{true};
}  // namespace

bool set_log_echo(bool echo) { return g_log_echo.exchange(echo); }

void RunDirectory::log(const std::string& line) const {
  if (!writes_run_files()) return;
  if (g_log_echo) {
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
  }
  std::ofstream(file("log.txt"), std::ios::app) << line << "\n";
}

CsvSeries::CsvSeries() : digest_(kFnvOffsetBasis) {}

CsvSeries::CsvSeries(const std::string& path, const std::string& header) : path_(path), digest_(kFnvOffsetBasis) {
  if (writes_run_files()) {
    file_ = std::fopen(path.c_str(), "w");
    if (!file_) throw IoError(path + ": cannot open for writing");
  }
  row(header);
}

CsvSeries CsvSeries::resume(const std::string& path, const SeriesMark& at, const std::string& header, bool verify) {
  std::error_code ec;
  const long bytes = at.bytes;
  if (!std::filesystem::exists(path) || static_cast<long>(std::filesystem::file_size(path)) < bytes)
    throw InputError(path + ": the series is shorter than the checkpoint says; cannot resume");
  std::string first;
  std::getline(std::ifstream(path), first);
  if (first != header)
    throw InputError(path + ": its columns (" + first + ") are not this version's (" + header +
                     "); the run was started by another version of sandwall and cannot be resumed by this one");
  CsvSeries s;
  std::string rows = read_text_file(path);
  rows.resize(static_cast<std::size_t>(bytes));
  fnv1a_bytes(s.digest_, rows.data(), rows.size());
  if (verify && s.digest_ != at.digest)
    throw InputError(path +
                     ": its rows up to the checkpoint are not the ones the run wrote (the file was edited or "
                     "damaged since); cannot resume — restore it, or start the run again");
  s.path_ = path;
  s.bytes_ = bytes;
  if (!writes_run_files()) return s;
  std::filesystem::resize_file(path, static_cast<std::uintmax_t>(bytes), ec);
  if (ec) throw IoError(path + ": cannot cut the series back to the checkpoint (" + ec.message() + ")");
  s.file_ = std::fopen(path.c_str(), "a");
  if (!s.file_) throw IoError(path + ": cannot open for appending");
  return s;
}

CsvSeries::~CsvSeries() {
  if (file_) std::fclose(file_);
}

void CsvSeries::row(const std::string& line) {
  bytes_ += static_cast<long>(line.size()) + 1;
  fnv1a_bytes(digest_, line.data(), line.size());
  fnv1a_bytes(digest_, "\n", 1);
  if (!file_) return;  // not the writing process
  if (std::fputs(line.c_str(), file_) < 0 || std::fputc('\n', file_) == EOF || std::fflush(file_) != 0)
    throw IoError(path_ + ": writing failed (disk full?)");
}

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot be read");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

nlohmann::json read_json(const std::string& path) {
  const std::string text = read_text_file(path);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": unreadable JSON (" + std::string(e.what()) + ")");
  }
}

}  // namespace sandwall
