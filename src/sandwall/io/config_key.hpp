// ConfigKey: one key of a configuration declared once — its section and name, type,
// default, bounds or choices, unit and a line of meaning. A test reads its keys
// through their declarations (Config's getters take them), `sandwall check
// --effective` annotates the effective configuration with them, and the key tables of
// docs/configuration.md are generated from them (config_schema.hpp), so the code, the
// record of a run and the reference cannot disagree.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "sandwall/io/config.hpp"

namespace sandwall {

enum class KeyType { real, integer, boolean, choice, text, path, reals };

struct ConfigKey {
  std::string name;  // "section.key"
  KeyType type = KeyType::real;
  std::string unit;     // of a number: "Pa", "m", "-"; "" where it has none
  std::string meaning;  // one line of the docs' table
  // The default, of the key's type (a text is also a choice's).
  double real = 0.0;
  std::int64_t integer = 0;
  bool flag = false;
  std::string text;
  std::vector<double> reals;
  // What is allowed: a real's bounds, an integer's range, a choice's words.
  Bounds bounds;
  std::int64_t min = 0, max = 0;
  std::vector<std::string> choices;
  // Where the default or the allowed values need words the value cannot say ("0.1·d50",
  // "the material's"), they are shown as these; a default computed by the test is
  // passed to the getter (Config::real(key, fallback)).
  std::string default_shown;
  std::string allowed_shown;
  // A test's own default (test name, value) where it is not the key's.
  std::vector<std::pair<std::string, double>> test_defaults;

  static ConfigKey real_key(std::string name, double fallback, Bounds bounds, std::string unit, std::string meaning);
  static ConfigKey integer_key(std::string name, std::int64_t fallback, std::int64_t min, std::int64_t max,
                               std::string meaning);
  static ConfigKey boolean_key(std::string name, bool fallback, std::string meaning);
  static ConfigKey choice_key(std::string name, std::string fallback, std::vector<std::string> choices,
                              std::string meaning);
  static ConfigKey text_key(std::string name, std::string fallback, std::string meaning);
  static ConfigKey path_key(std::string name, std::string meaning);
  static ConfigKey reals_key(std::string name, std::vector<double> fallback, Bounds bounds, std::string unit,
                             std::string meaning);

  ConfigKey shown(std::string default_words) &&;
  ConfigKey allowing(std::string allowed_words) &&;
  ConfigKey in_test(std::string test, double fallback) &&;

  // The section ("shear"; "" at the top level) and the name within it.
  std::string section() const;
  std::string local_name() const;
  // The default of `test` (its own, else the key's), as a real or an integer.
  double real_for(const std::string& test) const;
  std::int64_t integer_for(const std::string& test) const;
  // The docs' cells.
  std::string default_cell() const;
  std::string allowed_cell() const;
};

// Reads a declared key (a fallback where the test computes the default).
double read_key(Config& c, const ConfigKey& k);
double read_key(Config& c, const ConfigKey& k, double fallback);
std::int64_t read_integer(Config& c, const ConfigKey& k, std::int64_t fallback);
std::int64_t read_integer(Config& c, const ConfigKey& k);
bool read_flag(Config& c, const ConfigKey& k);
bool read_flag(Config& c, const ConfigKey& k, bool fallback);
std::string read_choice(Config& c, const ConfigKey& k);
std::string read_choice(Config& c, const ConfigKey& k, const std::string& fallback);
std::string read_text(Config& c, const ConfigKey& k, const std::string& fallback);
std::string read_path(Config& c, const ConfigKey& k);
std::vector<double> read_reals(Config& c, const ConfigKey& k);

}  // namespace sandwall
