// Config: a TOML configuration file read through a schema that lives in the code.
// Every scenario asks for its keys with typed getters that state the default and the
// allowed range; a value outside it, of the wrong type, or a key nobody asked for is
// an InputError naming the file, the line, the key and what is allowed — before the
// first step. What was asked for (defaults filled in) is the effective configuration
// written into the run directory. `--set section.key=value` overrides any key.
#pragma once

#include <toml++/toml.h>

#include <cstdint>
#include <limits>
#include <set>
#include <string>
#include <vector>

namespace sandwall {

// An interval of allowed values; `describe()` says it in words for error messages.
struct Bounds {
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  bool lower_open = false;
  bool upper_open = false;

  static Bounds any() { return {}; }
  static Bounds positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Bounds non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
  static Bounds closed(double a, double b) { return {a, b, false, false}; }
  static Bounds half_open(double a, double b) { return {a, b, false, true}; }  // [a, b)
  bool contains(double v) const;
  std::string describe() const;
};

class Config {
 public:
  static Config from_file(const std::string& path);
  static Config from_string(const std::string& text, const std::string& name);

  // "section.key=value"; the value is read as TOML (numbers, true/false, "strings",
  // [arrays]); a bare word is taken as a string.
  void set(const std::string& assignment);
  // Sets a string key to `value` as it is (a path from the command line: no TOML
  // parsing, so quotes and backslashes in it stay what they are).
  void set_text(const std::string& key, const std::string& value);
  // How an error names where a set key came from: `origin` with {} for the key
  // (default "command line (--set {})"; the Python module names its arguments).
  void name_overrides(std::string origin) { overrides_origin_ = std::move(origin); }

  double real(const std::string& key, double fallback, Bounds bounds, const std::string& unit);
  std::int64_t integer(const std::string& key, std::int64_t fallback, std::int64_t min, std::int64_t max);
  bool boolean(const std::string& key, bool fallback);
  std::string choice(const std::string& key, const std::string& fallback, const std::vector<std::string>& allowed);
  std::string text(const std::string& key, const std::string& fallback);
  // A string key naming a file to read: a relative path is taken from the current
  // directory, as the shell would, and recorded absolute in the effective
  // configuration, so that a resume from any directory reads the same file.
  std::string path(const std::string& key);
  std::vector<double> reals(const std::string& key, const std::vector<double>& fallback, Bounds bounds,
                            const std::string& unit);

  bool has(const std::string& key) const;
  // After every getter has run: a key present in the file that nothing asked for.
  void reject_unknown() const;
  // An error about `key` with its location: "file:line: key 'a.b': what".
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;

  // The keys asked for so far ("section.key").
  const std::set<std::string>& asked() const { return known_; }
  // The effective configuration as TOML text, every key that was asked for.
  std::string effective() const;
  const std::string& name() const { return name_; }

 private:
  std::string name_;
  toml::table table_;
  toml::table effective_;
  std::set<std::string> known_;
  std::set<std::string> overridden_;
  std::string overrides_origin_ = "command line (--set {})";

  const toml::node* find(const std::string& key) const;
  std::string where(const std::string& key) const;
  void remember(const std::string& key, toml::node&& value);
};

}  // namespace sandwall
