#include "sandwall/io/run_directory.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "sandwall/core/error.hpp"

namespace sandwall {

RunDirectory::RunDirectory(std::string path) : path_(std::move(path)) {
  std::error_code ec;
  std::filesystem::create_directories(path_, ec);
  if (ec || !std::filesystem::is_directory(path_))
    throw InputError(path_ + ": cannot create the run directory (" + ec.message() + ")");
}

void write_file_atomically(const std::string& target, const std::string& text) {
  const std::string tmp = target + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << text;
    out.flush();
    if (!out) {
      std::filesystem::remove(tmp);
      throw InputError(target + ": writing failed (disk full or not writable?)");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, target, ec);
  if (ec) throw InputError(target + ": cannot rename into place (" + ec.message() + ")");
}

void RunDirectory::start_fresh(const std::string& effective_config) const {
  write_text("config.effective.toml", effective_config);
  for (const char* old : {"log.txt", "summary.json", "checkpoint", "snapshots", "vtk"})
    std::filesystem::remove_all(file(old));
}

void RunDirectory::write_text(const std::string& name, const std::string& text) const {
  write_file_atomically(file(name), text);
}

void RunDirectory::write_json(const std::string& name, const nlohmann::json& value) const {
  write_text(name, value.dump(2) + "\n");
}

void RunDirectory::log(const std::string& line) const {
  std::printf("%s\n", line.c_str());
  std::fflush(stdout);
  std::ofstream(file("log.txt"), std::ios::app) << line << "\n";
}

CsvSeries::CsvSeries(const std::string& path, const std::string& header) : path_(path) {
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw InputError(path + ": cannot open for writing");
  row(header);
}

CsvSeries CsvSeries::resume(const std::string& path, long bytes) {
  std::error_code ec;
  if (!std::filesystem::exists(path) || static_cast<long>(std::filesystem::file_size(path)) < bytes)
    throw InputError(path + ": the series is shorter than the checkpoint says; cannot resume");
  std::filesystem::resize_file(path, static_cast<std::uintmax_t>(bytes), ec);
  if (ec) throw InputError(path + ": cannot cut the series back to the checkpoint (" + ec.message() + ")");
  CsvSeries s;
  s.path_ = path;
  s.file_ = std::fopen(path.c_str(), "a");
  if (!s.file_) throw InputError(path + ": cannot open for appending");
  return s;
}

long CsvSeries::bytes() const { return std::ftell(file_); }

CsvSeries::~CsvSeries() {
  if (file_) std::fclose(file_);
}

void CsvSeries::row(const std::string& line) {
  if (std::fputs(line.c_str(), file_) < 0 || std::fputc('\n', file_) == EOF || std::fflush(file_) != 0)
    throw InputError(path_ + ": writing failed (disk full?)");
}

std::vector<std::vector<double>> read_csv_rows(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot be read");
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) v.push_back(std::stod(cell));
    rows.push_back(std::move(v));
  }
  return rows;
}

}  // namespace sandwall
