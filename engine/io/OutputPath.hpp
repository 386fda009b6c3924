// Where a run may write, checked before anything is computed. A run writes its result file and,
// beside it, only files of its own making: <out>.partial (the result while it is written),
// <out>.checkpoint (+ .tmp while it is written) and the XDMF index (+ .partial). The program
// replaces such files from an earlier run and never anything else: each of these paths must be
// absent or a regular file of the kind the program writes there (HDF5 or XDMF), none may be one of
// the run's input files, and the directory must be writable (a missing one is created).
#pragma once

#include <string>
#include <vector>

namespace gyrify {

// The paths a run writes for the result file `output`: the result, its .partial, the checkpoint
// and its .tmp, the ParaView view and its .partial, the XDMF index and its .partial (in this
// order).
std::vector<std::string> output_companions(const std::string& output);

// Why a run cannot write `output` (one line naming the path), or "" if it can; creates the
// directory when it is missing. `inputs`: files the run reads (scene, sweep, --from result).
std::string prepare_output_path(const std::string& output, const std::vector<std::string>& inputs);

// Deletes `path` if it is a regular file (one of the program's own temporary files); never
// throws. For cleaning up after a failed write.
void remove_own_temporary(const std::string& path) noexcept;

}  // namespace gyrify
