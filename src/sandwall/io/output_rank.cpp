#include "sandwall/io/output_rank.hpp"

namespace sandwall {
namespace {

bool writer = true;

}  // namespace

bool writes_run_files() { return writer; }
void set_writes_run_files(bool writes) { writer = writes; }

}  // namespace sandwall
