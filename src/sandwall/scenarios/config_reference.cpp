#include "sandwall/scenarios/config_reference.hpp"

#include <fmt/core.h>

#include <map>
#include <sstream>

#include "sandwall/core/error.hpp"
#include "sandwall/scenarios/lab_test_registry.hpp"

namespace sandwall {
namespace {

// Every declared key once, the shared ones first, then each test's own.
std::vector<const ConfigKey*> all_keys() {
  std::vector<const ConfigKey*> keys = shared_keys();
  for (const LabTestKind& kind : lab_test_kinds())
    for (const ConfigKey* k : kind.keys()) keys.push_back(k);
  return keys;
}

std::string marker(const std::string& section) {
  return section.empty() ? "<!-- keys: top level -->" : "<!-- keys: [" + section + "] -->";
}

constexpr const char* kEnd = "<!-- end keys -->";

}  // namespace

std::vector<std::string> reference_sections() {
  std::vector<std::string> sections{""};
  for (const ConfigKey* k : all_keys()) {
    bool known = false;
    for (const std::string& s : sections) known = known || s == k->section();
    if (!known) sections.push_back(k->section());
  }
  return sections;
}

std::string key_table(const std::string& section) {
  std::string table = "| key | default | allowed | meaning |\n|---|---|---|---|\n";
  if (section.empty()) {
    std::string names;
    for (const std::string& n : lab_test_names()) names += (names.empty() ? "`\"" : ", `\"") + n + "\"`";
    return table + "| `scenario` | — (required) | " + names + " | which test the file runs |\n";
  }
  for (const ConfigKey* k : all_keys())
    if (k->section() == section)
      table +=
          fmt::format("| `{}` | {} | {} | {} |\n", k->local_name(), k->default_cell(), k->allowed_cell(), k->meaning);
  return table;
}

namespace {

// `out` with the block after `open` (up to kEnd) replaced by `table`.
void replace_block(std::string& out, const std::string& open, const std::string& end, const std::string& table,
                   const std::string& what) {
  const auto begin = out.find(open);
  if (begin == std::string::npos)
    throw InputError("the reference has no table of " + what + " (a line '" + open + "')");
  const auto body = begin + open.size() + 1;
  const auto stop = out.find(end, body);
  if (stop == std::string::npos) throw InputError("the table after '" + open + "' is not closed ('" + end + "')");
  out.replace(body, stop - body, table);
}

}  // namespace

std::string with_key_tables(const std::string& document) {
  std::string out = document;
  for (const LabTestKind& kind : lab_test_kinds())
    replace_block(out, "<!-- series: " + kind.name + " -->", "<!-- end series -->", kind.series_table,
                  "the series of " + kind.name);
  for (const std::string& section : reference_sections()) {
    const std::string open = marker(section);
    replace_block(out, open, kEnd, key_table(section),
                  section.empty() ? std::string("the top level") : "[" + section + "]");
  }
  return out;
}

std::string annotated_effective(const std::string& effective) {
  std::map<std::string, const ConfigKey*> declared;
  for (const ConfigKey* k : all_keys()) declared[k->name] = k;
  std::istringstream in(effective);
  std::string out, section, line;
  while (std::getline(in, line)) {
    if (line.size() > 2 && line.front() == '[' && line.back() == ']') section = line.substr(1, line.size() - 2);
    const auto eq = line.find(" = ");
    if (eq != std::string::npos && line.front() != '#') {
      const std::string name = section.empty() ? line.substr(0, eq) : section + "." + line.substr(0, eq);
      if (const auto it = declared.find(name); it != declared.end() && !it->second->meaning.empty()) {
        const ConfigKey& k = *it->second;
        out += "# " + k.meaning + (k.unit.empty() || k.unit == "-" ? std::string() : " [" + k.unit + "]") + "\n";
      }
    }
    out += line + "\n";
  }
  return out;
}

}  // namespace sandwall
