#pragma once
// Distributes the radii of a calibration over MPI ranks (`mpirun -np N fe_contact run …`):
// job k of the (pair, radius) list runs on rank k mod N; rank 0 gathers the finished radii in
// job order and assembles the table, so the file does not depend on N. One rank = serial run.
#include <mpi.h>

#include "madem_fe/calibration.h"

namespace madem::fe {

/// On rank 0: the complete table. On other ranks: an empty table (their radii went to rank 0).
/// `done` is called on the rank that computed the radius.
table::ContactTable make_fe_table_distributed(const FeCalibrationSpec& spec, const std::string& resolved_config,
                                              MPI_Comm comm, const RadiusProgress& progress = {},
                                              const RadiusDone& done = {});

}  // namespace madem::fe
