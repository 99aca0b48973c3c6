#pragma once
// External superelement data: reduced matrices in HDF5 (layout in
// docs/model-format.md, "Superelement HDF5 layout"). scripts/superelement_csv_to_h5.py
// converts the plain-text form (CSV matrices + frames table) to it.
#include <string>

#include "src/model/superelement_spec.hpp"

namespace boresight::model {

/// Read and check the file layout (not the matrices' physics: checkReduced).
/// Throws InputError naming `path`, `where` (the model element) and the reason.
ReducedSuperelement readSuperelementHdf5(const std::string& path, const std::string& where);

/// Write `r` in the same layout (atomically). Throws RunError on I/O failure.
void writeSuperelementHdf5(const std::string& path, const ReducedSuperelement& r);

}  // namespace boresight::model
