#include "sandwall/io/sealed_json.hpp"

#include <fmt/core.h>

#include "sandwall/core/error.hpp"
#include "sandwall/core/fnv_hash.hpp"

namespace sandwall {

namespace {
constexpr const char* kKey = "checksum";

std::string checksum_of(const nlohmann::json& record) {
  const std::string text = record.dump();
  std::uint64_t h = kFnvOffsetBasis;
  fnv1a_bytes(h, text.data(), text.size());
  return digest_hex(h);
}
}  // namespace

std::string digest_hex(std::uint64_t hash) { return fmt::format("{:016x}", hash); }

nlohmann::json sealed(nlohmann::json record) {
  record.erase(kKey);
  const std::string sum = checksum_of(record);
  record[kKey] = sum;
  return record;
}

bool unseal(nlohmann::json& record, const std::string& path) {
  if (!record.is_object() || !record.contains(kKey)) return false;
  const nlohmann::json stored = record[kKey];
  record.erase(kKey);
  if (!stored.is_string() || stored.get<std::string>() != checksum_of(record))
    throw InputError(path +
                     ": its checksum does not match its content (the file was edited or damaged); it cannot be "
                     "trusted to continue from");
  return true;
}

}  // namespace sandwall
