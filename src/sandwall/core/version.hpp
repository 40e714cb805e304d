// The version of this build: `sandwall --version`, and the `sandwall_version` of every
// summary.json, so that a result can be traced to the code that produced it.
#pragma once

namespace sandwall {

extern const char* const kVersion;  // the project version, e.g. "0.1.0"
extern const char* const kCommit;   // the commit built from ("-modified": with local changes), or "unknown"

}  // namespace sandwall
