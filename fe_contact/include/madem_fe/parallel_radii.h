#pragma once
// Distributes a calibration over MPI ranks (`mpirun -np N fe_contact run …`). The N ranks form
// G = N / P groups of P ranks; the jobs of each batch of radii (calibration.h: the spec's radii,
// then the node check's midpoints) are dealt to the groups largest first, each to the least
// loaded group (assign_jobs: the same on every rank), whose P ranks share that radius'
// cells (sphere_plane_contact.h). Every rank receives every finished radius from its group's
// first rank (each decides the next batch alike); rank 0 returns the table. With P = 1 (radii over
// ranks) each radius is computed by one process, and the small tables of the tests come out the
// same bit for bit for any N (and a midpoint made a radius = a single run at its radius, tested)
// — but not always on the production mesh: in the w7 table (2026-12-18) one radius computed in
// a 2-rank run differs from a single run at the same radius bits by 1e-12 of its force and one
// Newton iteration of 1790 (separate single runs agree bit for bit), so a radius can depend on
// what its process computed before (cause not found; VALIDATION.md "Radius nodes"); with P > 1 the
// numbers differ from a serial run by round-off only (~1e-12: sums in another order) and are
// the same bit for bit every run (each rank factorises the whole tangent, linear_solver.h).
// One rank = serial run.
//   P = processes_per_radius, or if 0: 1 when there are at least N jobs, else N / G with G the
//   largest divisor of N not above the number of jobs (one radius on 2 ranks: P = 2).
#include <mpi.h>

#include "madem_fe/calibration.h"

namespace madem::fe {

/// The group of each job: longest-processing-time-first by the cost estimate R* / cell_factor.
std::vector<int> assign_jobs(const std::vector<RadiusJob>& jobs, int n_groups);

/// The P of the header comment; throws madem::Error if P does not divide the number of ranks.
unsigned processes_per_radius(unsigned n_ranks, std::size_t n_jobs, unsigned requested);

/// On rank 0: the complete table. On other ranks: an empty table (their radii went to rank 0).
/// `progress` and `done` are called on the first rank of the group that computed the radius.
table::ContactTable make_fe_table_distributed(const FeCalibrationSpec& spec, const std::string& resolved_config,
                                              MPI_Comm comm, const RadiusProgress& progress = {},
                                              const RadiusDone& done = {}, unsigned requested_processes_per_radius = 0);

}  // namespace madem::fe
