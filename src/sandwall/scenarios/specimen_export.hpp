// Specimens out (`sandwall export`, docs/configuration.md "Packings in and out"): a
// run's prepared specimen, a snapshot or its failure state written for the reference
// codes — the peers' packing format (which `specimen.packing` reads back), YADE's
// text format (ymport.text), or a LAMMPS/LIGGGHTS data file (read_data, atom_style
// sphere). Positions and radii; velocities, rotations and contact histories stay in
// sandwall's own state files.
#pragma once

#include <string>
#include <vector>

namespace sandwall {

inline const std::vector<std::string> kExportFormats{"packing", "yade", "lammps-data"};

// Writes the state `label` of the run in `run_dir` ("specimen": specimen.state,
// "failure": failure.state, or a snapshot label of snapshots/index.json) in `format`
// (one of kExportFormats) to `output` (empty: RUN_DIR/export/<label>_<format>.<ext>);
// returns the path written. The state is read with the run's own configuration and
// checked against it (InputError when it is not that run's).
std::string export_specimen(const std::string& run_dir, const std::string& label, const std::string& format,
                            const std::string& output);

}  // namespace sandwall
