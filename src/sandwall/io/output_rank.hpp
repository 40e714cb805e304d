// Which process of a run writes its files and prints its progress. In a run
// decomposed over MPI ranks (docs/engine.md "Domain decomposition") every rank
// computes the same records from the same whole specimen, and rank 0 alone writes
// them: the run directory holds what one process would have written, once. A
// process that is not the writer reads files as any other (a resume's checkpoint),
// writes none, and prints nothing. One process is always the writer.
#pragma once

namespace sandwall {

bool writes_run_files();
void set_writes_run_files(bool writes);

}  // namespace sandwall
