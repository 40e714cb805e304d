// Records a resume or a loaded specimen trusts (checkpoint/driver.json,
// specimen.state.json) carry a checksum of their own content: an edited or damaged
// digit is refused, as a damaged state file is (world_state.cpp), instead of giving
// another run. The checksum is 64-bit FNV-1a over the record's compact JSON text
// without its "checksum" key (nlohmann's text is canonical: keys sorted, numbers in
// their shortest round-trip form), written as 16 hex digits.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace sandwall {

// `record` with its "checksum" key added (or replaced).
nlohmann::json sealed(nlohmann::json record);

// Checks and removes the checksum of `record`, read from `path`; an InputError naming
// the file when it does not match. Returns false (and checks nothing) for a record
// written before records were sealed, which has none.
bool unseal(nlohmann::json& record, const std::string& path);

// 16 hex digits of the FNV-1a hash of `bytes`: the digest of a series' rows.
std::string digest_hex(std::uint64_t hash);

}  // namespace sandwall
