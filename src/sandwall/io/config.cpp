#include "sandwall/io/config.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "sandwall/core/error.hpp"

namespace sandwall {
namespace {

std::string number_text(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

std::vector<std::string> split_key(const std::string& key) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(key);
  while (std::getline(in, part, '.')) parts.push_back(part);
  return parts;
}

// The table that holds the last part of a dotted key, created where missing.
toml::table& parent_table(toml::table& root, const std::vector<std::string>& parts) {
  toml::table* t = &root;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    auto* next = (*t)[parts[i]].as_table();
    if (!next) {
      t->insert_or_assign(parts[i], toml::table{});
      next = (*t)[parts[i]].as_table();
    }
    t = next;
  }
  return *t;
}

// Leaf keys of a table, dotted; arrays count as leaves.
void collect_keys(const toml::table& t, const std::string& prefix, std::vector<std::string>& out) {
  for (const auto& [k, node] : t) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const auto* sub = node.as_table())
      collect_keys(*sub, key, out);
    else
      out.push_back(key);
  }
}

// Levenshtein distance, for "did you mean".
std::size_t distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t prev = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cur = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, prev + (a[i - 1] == b[j - 1] ? std::size_t{0} : std::size_t{1})});
      prev = cur;
    }
  }
  return row[b.size()];
}

}  // namespace

bool Bounds::contains(double v) const {
  if (!std::isfinite(v)) return false;
  if (lower_open ? !(v > lower) : !(v >= lower)) return false;
  if (upper_open ? !(v < upper) : !(v <= upper)) return false;
  return true;
}

std::string Bounds::describe() const {
  const bool lo = std::isfinite(lower), hi = std::isfinite(upper);
  if (!lo && !hi) return "a finite number";
  if (lo && !hi) return std::string(lower_open ? "> " : "≥ ") + number_text(lower);
  if (!lo && hi) return std::string(upper_open ? "< " : "≤ ") + number_text(upper);
  return std::string("in ") + (lower_open ? "(" : "[") + number_text(lower) + ", " + number_text(upper) +
         (upper_open ? ")" : "]");
}

Config Config::from_file(const std::string& path) {
  Config c;
  c.name_ = path;
  try {
    c.table_ = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    const auto line = e.source().begin.line;
    if (line == 0) throw InputError(path + ": cannot read the configuration: " + std::string(e.description()));
    throw input_error_at(path, static_cast<long>(line), "TOML syntax error: " + std::string(e.description()));
  }
  return c;
}

Config Config::from_string(const std::string& text, const std::string& name) {
  Config c;
  c.name_ = name;
  try {
    c.table_ = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    throw input_error_at(name, static_cast<long>(e.source().begin.line),
                         "TOML syntax error: " + std::string(e.description()));
  }
  return c;
}

void Config::set(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) throw InputError("--set '" + assignment + "': expected section.key=value");
  const std::string key = assignment.substr(0, eq);
  std::string value = assignment.substr(eq + 1);
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    parsed = toml::table{{"v", value}};  // a bare word: a string
  }
  const auto parts = split_key(key);
  toml::table* t = &parent_table(table_, parts);
  t->insert_or_assign(parts.back(), *parsed.get("v"));
  overridden_.insert(key);
}

void Config::set_text(const std::string& key, const std::string& value) {
  const auto parts = split_key(key);
  parent_table(table_, parts).insert_or_assign(parts.back(), value);
  overridden_.insert(key);
}

const toml::node* Config::find(const std::string& key) const { return table_.at_path(key).node(); }

bool Config::has(const std::string& key) const { return find(key) != nullptr; }

std::string Config::where(const std::string& key) const {
  if (overridden_.count(key)) return fmt::format(fmt::runtime(overrides_origin_), key);
  const toml::node* n = find(key);
  if (n && n->source().begin.line > 0) return name_ + ":" + std::to_string(n->source().begin.line);
  return name_;
}

void Config::fail(const std::string& key, const std::string& what) const {
  throw InputError(where(key) + ": key '" + key + "': " + what);
}

void Config::remember(const std::string& key, toml::node&& value) {
  known_.insert(key);
  const auto parts = split_key(key);
  toml::table* t = &parent_table(effective_, parts);
  if (auto* v = value.as_floating_point())
    t->insert_or_assign(parts.back(), v->get());
  else if (auto* i = value.as_integer())
    t->insert_or_assign(parts.back(), i->get());
  else if (auto* b = value.as_boolean())
    t->insert_or_assign(parts.back(), b->get());
  else if (auto* s = value.as_string())
    t->insert_or_assign(parts.back(), s->get());
  else if (auto* a = value.as_array())
    t->insert_or_assign(parts.back(), *a);
}

double Config::real(const std::string& key, double fallback, Bounds bounds, const std::string& unit) {
  double v = fallback;
  if (const toml::node* n = find(key)) {
    if (auto f = n->value<double>(); f && (n->is_floating_point() || n->is_integer()))
      v = *f;
    else
      fail(key, "expected a number" + (unit.empty() ? std::string() : " (" + unit + ")"));
    if (!bounds.contains(v))
      fail(key, number_text(v) + " is not allowed: must be " + bounds.describe() +
                    (unit.empty() ? std::string() : " (" + unit + ")"));
  }
  remember(key, toml::value<double>(v));
  return v;
}

std::int64_t Config::integer(const std::string& key, std::int64_t fallback, std::int64_t min, std::int64_t max) {
  std::int64_t v = fallback;
  if (const toml::node* n = find(key)) {
    if (!n->is_integer()) fail(key, "expected an integer");
    v = n->as_integer()->get();
    if (v < min || v > max)
      fail(key, std::to_string(v) + " is not allowed: must be in [" + std::to_string(min) + ", " + std::to_string(max) +
                    "]");
  }
  remember(key, toml::value<std::int64_t>(v));
  return v;
}

bool Config::boolean(const std::string& key, bool fallback) {
  bool v = fallback;
  if (const toml::node* n = find(key)) {
    if (!n->is_boolean()) fail(key, "expected true or false");
    v = n->as_boolean()->get();
  }
  remember(key, toml::value<bool>(v));
  return v;
}

std::string Config::choice(const std::string& key, const std::string& fallback,
                           const std::vector<std::string>& allowed) {
  std::string v = fallback;
  if (const toml::node* n = find(key)) {
    if (!n->is_string()) fail(key, "expected a string");
    v = n->as_string()->get();
    bool ok = false;
    std::string list;
    for (const auto& a : allowed) {
      ok = ok || a == v;
      list += (list.empty() ? "" : ", ") + ("\"" + a + "\"");
    }
    if (!ok) fail(key, "\"" + v + "\" is not allowed: one of " + list);
  }
  remember(key, toml::value<std::string>(v));
  return v;
}

std::string Config::text(const std::string& key, const std::string& fallback) {
  std::string v = fallback;
  if (const toml::node* n = find(key)) {
    if (!n->is_string()) fail(key, "expected a string");
    v = n->as_string()->get();
  }
  remember(key, toml::value<std::string>(v));
  return v;
}

std::string Config::path(const std::string& key) {
  std::string v = text(key, "");
  if (v.empty() || std::filesystem::path(v).is_absolute()) return v;
  std::error_code ec;
  const std::filesystem::path absolute = std::filesystem::absolute(v, ec);
  if (ec) fail(key, "'" + v + "' cannot be made an absolute path (" + ec.message() + ")");
  v = absolute.lexically_normal().string();
  remember(key, toml::value<std::string>(v));
  return v;
}

std::vector<double> Config::reals(const std::string& key, const std::vector<double>& fallback, Bounds bounds,
                                  const std::string& unit) {
  std::vector<double> v = fallback;
  if (const toml::node* n = find(key)) {
    const toml::array* a = n->as_array();
    if (!a) fail(key, "expected an array of numbers" + (unit.empty() ? std::string() : " (" + unit + ")"));
    v.clear();
    for (const auto& e : *a) {
      auto f = e.value<double>();
      if (!f || !(e.is_floating_point() || e.is_integer())) fail(key, "every element must be a number");
      if (!bounds.contains(*f))
        fail(key, "element " + number_text(*f) + " is not allowed: must be " + bounds.describe());
      v.push_back(*f);
    }
  }
  toml::array arr;
  for (double x : v) arr.push_back(x);
  known_.insert(key);
  remember(key, std::move(arr));
  return v;
}

void Config::reject_unknown() const {
  std::vector<std::string> keys;
  collect_keys(table_, "", keys);
  for (const std::string& k : keys) {
    if (known_.count(k)) continue;
    // Suggest the closest known key.
    std::string best;
    std::size_t best_d = 1000;
    for (const std::string& known : known_) {
      const std::size_t d = distance(k, known);
      if (d < best_d) {
        best_d = d;
        best = known;
      }
    }
    const auto dot = k.rfind('.');
    const std::string section = dot == std::string::npos ? "" : k.substr(0, dot);
    const std::string name = dot == std::string::npos ? k : k.substr(dot + 1);
    // The same name in another section is the likeliest slip (triaxial.servo_gain for
    // specimen.servo_gain); else the closest spelling.
    std::string elsewhere;
    for (const std::string& known : known_) {
      const auto kd = known.rfind('.');
      if (kd != std::string::npos && known.substr(kd + 1) == name) elsewhere = known;
    }
    std::string hint = !elsewhere.empty()
                           ? " ('" + name + "' is a key of [" + elsewhere.substr(0, elsewhere.rfind('.')) +
                                 "]: did you mean '" + elsewhere + "'?)"
                       : best_d <= 3 ? " (did you mean '" + best + "'?)"
                                     : "";
    std::string known_here;
    for (const std::string& known : known_) {
      const auto kd = known.rfind('.');
      if ((kd == std::string::npos ? "" : known.substr(0, kd)) == section)
        known_here += (known_here.empty() ? "" : ", ") + known.substr(kd == std::string::npos ? 0 : kd + 1);
    }
    fail(k, "unknown key" + hint + (known_here.empty() ? "" : "; known keys in [" + section + "]: " + known_here));
  }
}

std::string Config::effective() const {
  std::ostringstream out;
  out << "# effective configuration: every setting used, defaults filled in (SI units)\n";
  out << effective_ << "\n";
  return out.str();
}

}  // namespace sandwall
