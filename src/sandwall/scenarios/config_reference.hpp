// The configuration's reference generated from the key declarations (config_key.hpp)
// of the shared sections and of every registered test (lab_test_registry.hpp): the
// key tables of docs/configuration.md, and the annotated effective configuration of
// `sandwall check --effective`. In the docs each table stands between
//   <!-- keys: [section] -->   and   <!-- end keys -->
// (`<!-- keys: top level -->` for `scenario`), and each test's series.csv columns
// between `<!-- series: <test> -->` and `<!-- end series -->`; `sandwall keys --write FILE`
// regenerates them in place, and a test fails when the file in the repository is not
// what the declarations generate.
#pragma once

#include <string>
#include <vector>

namespace sandwall {

// The sections in the order the docs give them ("" the top level).
std::vector<std::string> reference_sections();
// The markdown table of `section`'s keys: | key | default | allowed | meaning |.
std::string key_table(const std::string& section);
// `document` with every key and series table regenerated; an InputError names a
// section whose block is missing or unclosed.
std::string with_key_tables(const std::string& document);
// The effective configuration `effective` (TOML) with each declared key's unit and
// meaning as a comment line above it.
std::string annotated_effective(const std::string& effective);

}  // namespace sandwall
