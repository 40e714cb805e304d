#include "sandwall/io/config_key.hpp"

#include <fmt/core.h>

#include <cmath>
#include <limits>

namespace sandwall {
namespace {

// A number as the docs write it: 2600, 0.3, 3e8, 1e-5.
std::string docs_number(double v) {
  std::string s = fmt::format("{:g}", v);
  const auto e = s.find('e');
  if (e == std::string::npos) return s;
  std::string exponent = s.substr(e + 1);
  const bool negative = exponent[0] == '-';
  exponent.erase(0, 1);
  while (exponent.size() > 1 && exponent[0] == '0') exponent.erase(0, 1);
  return s.substr(0, e) + "e" + (negative ? "-" : "") + exponent;
}

std::string quoted_list(const std::vector<std::string>& words) {
  std::string listed;
  for (const std::string& w : words) listed += (listed.empty() ? "`\"" : ", `\"") + w + "\"`";
  return listed;
}

std::string with_unit(std::string text, const std::string& unit) {
  return unit.empty() || unit == "-" ? text : text + " " + unit;
}

// Bounds as the docs write them: "> 0", "≥ 0", "[0, 90)".
std::string bounds_words(const Bounds& b) {
  const bool lo = std::isfinite(b.lower), hi = std::isfinite(b.upper);
  if (!lo && !hi) return "any";
  if (lo && !hi) return std::string(b.lower_open ? "> " : "≥ ") + docs_number(b.lower);
  if (!lo && hi) return std::string(b.upper_open ? "< " : "≤ ") + docs_number(b.upper);
  return std::string(b.lower_open ? "(" : "[") + docs_number(b.lower) + ", " + docs_number(b.upper) +
         (b.upper_open ? ")" : "]");
}

}  // namespace

ConfigKey ConfigKey::real_key(std::string name, double fallback, Bounds bounds, std::string unit, std::string meaning) {
  ConfigKey k;
  k.name = std::move(name);
  k.type = KeyType::real;
  k.real = fallback;
  k.bounds = bounds;
  k.unit = std::move(unit);
  k.meaning = std::move(meaning);
  return k;
}

ConfigKey ConfigKey::integer_key(std::string name, std::int64_t fallback, std::int64_t min, std::int64_t max,
                                 std::string meaning) {
  ConfigKey k;
  k.name = std::move(name);
  k.type = KeyType::integer;
  k.integer = fallback;
  k.min = min;
  k.max = max;
  k.meaning = std::move(meaning);
  return k;
}

ConfigKey ConfigKey::boolean_key(std::string name, bool fallback, std::string meaning) {
  ConfigKey k;
  k.name = std::move(name);
  k.type = KeyType::boolean;
  k.flag = fallback;
  k.meaning = std::move(meaning);
  return k;
}

ConfigKey ConfigKey::choice_key(std::string name, std::string fallback, std::vector<std::string> choices,
                                std::string meaning) {
  ConfigKey k;
  k.name = std::move(name);
  k.type = KeyType::choice;
  k.text = std::move(fallback);
  k.choices = std::move(choices);
  k.meaning = std::move(meaning);
  return k;
}

ConfigKey ConfigKey::text_key(std::string name, std::string fallback, std::string meaning) {
  ConfigKey k;
  k.name = std::move(name);
  k.type = KeyType::text;
  k.text = std::move(fallback);
  k.meaning = std::move(meaning);
  return k;
}

ConfigKey ConfigKey::path_key(std::string name, std::string meaning) {
  ConfigKey k;
  k.name = std::move(name);
  k.type = KeyType::path;
  k.meaning = std::move(meaning);
  return k;
}

ConfigKey ConfigKey::reals_key(std::string name, std::vector<double> fallback, Bounds bounds, std::string unit,
                               std::string meaning) {
  ConfigKey k;
  k.name = std::move(name);
  k.type = KeyType::reals;
  k.reals = std::move(fallback);
  k.bounds = bounds;
  k.unit = std::move(unit);
  k.meaning = std::move(meaning);
  return k;
}

ConfigKey ConfigKey::shown(std::string default_words) && {
  default_shown = std::move(default_words);
  return std::move(*this);
}

ConfigKey ConfigKey::allowing(std::string allowed_words) && {
  allowed_shown = std::move(allowed_words);
  return std::move(*this);
}

ConfigKey ConfigKey::in_test(std::string test, double fallback) && {
  test_defaults.emplace_back(std::move(test), fallback);
  return std::move(*this);
}

std::string ConfigKey::section() const {
  const auto dot = name.find('.');
  return dot == std::string::npos ? std::string() : name.substr(0, dot);
}

std::string ConfigKey::local_name() const {
  const auto dot = name.find('.');
  return dot == std::string::npos ? name : name.substr(dot + 1);
}

double ConfigKey::real_for(const std::string& test) const {
  for (const auto& [t, v] : test_defaults)
    if (t == test) return v;
  return type == KeyType::integer ? static_cast<double>(integer) : real;
}

std::int64_t ConfigKey::integer_for(const std::string& test) const {
  for (const auto& [t, v] : test_defaults)
    if (t == test) return static_cast<std::int64_t>(v);
  return integer;
}

std::string ConfigKey::default_cell() const {
  std::string cell;
  switch (type) {
    case KeyType::real:
      cell = docs_number(real);
      break;
    case KeyType::integer:
      cell = docs_number(static_cast<double>(integer));
      break;
    case KeyType::boolean:
      cell = flag ? "true" : "false";
      break;
    case KeyType::choice:
    case KeyType::text:
      cell = "`\"" + text + "\"`";
      break;
    case KeyType::path:
      cell = "`\"\"`";
      break;
    case KeyType::reals: {
      std::string listed;
      for (double v : reals) listed += (listed.empty() ? "" : ", ") + docs_number(v);
      cell = "`[" + listed + "]`";
      break;
    }
  }
  if (!default_shown.empty()) cell = default_shown;
  if (!test_defaults.empty()) {
    std::string others;
    for (const auto& [t, v] : test_defaults) {
      std::string test_words = t;
      for (char& ch : test_words)
        if (ch == '_') ch = ' ';
      others += (others.empty() ? "" : "; ") + test_words + " " + docs_number(v);
    }
    cell += " (" + others + ")";
  }
  return cell;
}

std::string ConfigKey::allowed_cell() const {
  if (!allowed_shown.empty()) return allowed_shown;
  switch (type) {
    case KeyType::real:
    case KeyType::reals:
      return with_unit(bounds_words(bounds), unit);
    case KeyType::integer:
      if (max == std::numeric_limits<std::int64_t>::max()) return "≥ " + docs_number(static_cast<double>(min));
      return fmt::format("[{}, {}]", docs_number(static_cast<double>(min)), docs_number(static_cast<double>(max)));
    case KeyType::boolean:
      return "bool";
    case KeyType::choice:
      return quoted_list(choices);
    case KeyType::text:
      return "text";
    case KeyType::path:
      return "path";
  }
  return {};
}

double read_key(Config& c, const ConfigKey& k) { return c.real(k.name, k.real, k.bounds, k.unit); }
double read_key(Config& c, const ConfigKey& k, double fallback) { return c.real(k.name, fallback, k.bounds, k.unit); }
std::int64_t read_integer(Config& c, const ConfigKey& k) { return c.integer(k.name, k.integer, k.min, k.max); }
std::int64_t read_integer(Config& c, const ConfigKey& k, std::int64_t fallback) {
  return c.integer(k.name, fallback, k.min, k.max);
}
bool read_flag(Config& c, const ConfigKey& k) { return c.boolean(k.name, k.flag); }
bool read_flag(Config& c, const ConfigKey& k, bool fallback) { return c.boolean(k.name, fallback); }
std::string read_choice(Config& c, const ConfigKey& k) { return c.choice(k.name, k.text, k.choices); }
std::string read_choice(Config& c, const ConfigKey& k, const std::string& fallback) {
  return c.choice(k.name, fallback, k.choices);
}
std::string read_text(Config& c, const ConfigKey& k, const std::string& fallback) { return c.text(k.name, fallback); }
std::string read_path(Config& c, const ConfigKey& k) { return c.path(k.name); }
std::vector<double> read_reals(Config& c, const ConfigKey& k) { return c.reals(k.name, k.reals, k.bounds, k.unit); }

}  // namespace sandwall
