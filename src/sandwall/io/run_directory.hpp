// RunDirectory: everything a run produces, in one place (docs/configuration.md "The run directory"): the effective
// configuration, the series, the summary, the log. Files are written to a temporary
// name and renamed, so an interrupted run never leaves a half-written summary. Only
// the process that writes a run's files writes any (output_rank.hpp): the others'
// writes, logs and series rows do nothing.
#pragma once

#include <cstdint>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace sandwall {

// Writes `text` to a temporary file next to `path`, then renames it into place; an
// InputError naming the file when the disk is full or the place not writable.
void write_file_atomically(const std::string& path, const std::string& text);

class RunDirectory {
 public:
  // Creates `path` (and parents); an InputError if that is impossible.
  explicit RunDirectory(std::string path);
  // The run directory of a run that exists (for `analyze`, `export`, `plot`): an
  // InputError, and nothing created, when `path` is not a directory holding a run's
  // config.effective.toml.
  static RunDirectory existing(const std::string& path);

  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }

  // Takes the directory's lock (run.lock, flock) for this process's lifetime, so that
  // no second process writes into it meanwhile; `command` (run, resume, sweep,
  // analyze) is recorded in the lock file for the message the second one gets: an
  // InputError naming the holder. The operating system releases it when the process
  // ends, however it ends.
  void lock(const std::string& command);
  // Gives the lock up before this process ends (a test closed in Python); copies of
  // this RunDirectory that share it hold it until they go.
  void unlock();

  // A new run in this directory: an InputError if it holds anything already (but
  // the configuration and log of a run that stopped at an input error), unless
  // `overwrite`, which removes only the files a run writes (kRunFiles); then writes
  // the run's effective configuration. Returns what was kept (paths relative to the
  // directory): the files a run does not write, for the log to say so.
  std::vector<std::string> start_fresh(const std::string& effective_config, bool overwrite) const;

  void write_text(const std::string& name, const std::string& text) const;
  void write_json(const std::string& name, const nlohmann::json& value) const;

  // Appends a line to log.txt and echoes it on stdout (unless set_log_echo(false)).
  void log(const std::string& line) const;

 private:
  std::string path_;
  std::shared_ptr<int> lock_fd_;  // open while the lock is held; copies share it
};

// Whether the run directories' log lines are echoed on stdout (default: yes): the
// Python module turns it off for a call made with progress=False. Returns the setting
// it replaces.
bool set_log_echo(bool echo);

// The files a run (and `analyze`, `plot`) writes into its directory, as names or
// patterns ('*': any run of characters) relative to it (docs/configuration.md "The run
// directory"): the only ones `start_fresh(…, true)` removes, with their temporary
// ".tmp" files.
extern const std::vector<std::string> kRunFiles;

// Where a series stood when a checkpoint was taken: its length and the FNV-1a digest
// of those bytes, so that a resume appends only to the rows it wrote.
struct SeriesMark {
  long bytes = 0;
  std::uint64_t digest = 0;  // of the first `bytes` bytes (0 with bytes = 0: no series)
};

// A CSV file written row by row and flushed every row, so that a crash loses nothing
// that was recorded. The header carries the units.
class CsvSeries {
 public:
  CsvSeries(const std::string& path, const std::string& header);
  // Continues a series after a restart: the file is cut back to `at.bytes` (what had
  // been written when the checkpoint was taken) and appended to. A file whose first
  // line is not `header` (a run started by a version with other columns) is refused:
  // appending would put rows under the wrong names; so is one whose first `at.bytes`
  // are not the rows the checkpoint saw (`at.digest`; not checked where `verify` is
  // false: a checkpoint written before series were digested).
  static CsvSeries resume(const std::string& path, const SeriesMark& at, const std::string& header, bool verify = true);
  ~CsvSeries();
  CsvSeries(CsvSeries&& o) noexcept : file_(o.file_), path_(std::move(o.path_)), bytes_(o.bytes_), digest_(o.digest_) {
    o.file_ = nullptr;
  }
  CsvSeries(const CsvSeries&) = delete;
  CsvSeries& operator=(const CsvSeries&) = delete;
  void row(const std::string& line);
  long bytes() const { return bytes_; }  // written so far (by the writing process, output_rank.hpp)
  SeriesMark mark() const { return {bytes_, digest_}; }

 private:
  CsvSeries();
  std::FILE* file_ = nullptr;  // none in a process that does not write the run's files
  std::string path_;
  long bytes_ = 0;
  std::uint64_t digest_;  // FNV-1a of the bytes written so far
};

// The whole of a text file; an InputError naming it when it cannot be read.
std::string read_text_file(const std::string& path);

// A JSON file of a run (an index, a summary); an InputError naming it when it cannot
// be read or parsed.
nlohmann::json read_json(const std::string& path);

}  // namespace sandwall
