#include "madem_fe/parallel_radii.h"

#include <cstring>
#include <stdexcept>

#include "madem/error.hpp"

namespace madem::fe {
namespace {

// RadiusCurves ↔ flat doubles (+ the convergence text), for MPI messages.
void put(std::vector<double>& b, const std::vector<double>& v) {
  b.push_back(static_cast<double>(v.size()));
  b.insert(b.end(), v.begin(), v.end());
}
std::vector<double> take(const std::vector<double>& b, std::size_t& pos) {
  const auto n = static_cast<std::size_t>(b.at(pos++));
  if (pos + n > b.size()) throw Error("fe_contact: corrupt radius message");
  std::vector<double> v(b.begin() + static_cast<std::ptrdiff_t>(pos), b.begin() + static_cast<std::ptrdiff_t>(pos + n));
  pos += n;
  return v;
}
std::vector<double> pack(const table::RadiusCurves& c) {
  std::vector<double> b{c.radius_nm, c.tabor_parameter, c.maugis_parameter};
  for (const table::BranchCurve* br : {&c.loading, &c.retraction}) {
    put(b, br->approach_nm);
    put(b, br->force_nN);
    put(b, br->energy_aJ);
    put(b, br->contact_radius_nm);
  }
  for (const table::JumpPoint* j : {&c.jump_in, &c.pull_off})
    b.insert(b.end(), {j->present ? 1.0 : 0.0, j->approach_nm, j->force_before_nN, j->force_after_nN,
                       j->energy_before_aJ, j->energy_after_aJ});
  return b;
}
table::RadiusCurves unpack(const std::vector<double>& b, std::string info) {
  table::RadiusCurves c;
  std::size_t pos = 3;
  c.radius_nm = b.at(0);
  c.tabor_parameter = b.at(1);
  c.maugis_parameter = b.at(2);
  for (table::BranchCurve* br : {&c.loading, &c.retraction}) {
    br->approach_nm = take(b, pos);
    br->force_nN = take(b, pos);
    br->energy_aJ = take(b, pos);
    br->contact_radius_nm = take(b, pos);
  }
  for (table::JumpPoint* j : {&c.jump_in, &c.pull_off}) {
    j->present = b.at(pos) != 0.0;
    j->approach_nm = b.at(pos + 1);
    j->force_before_nN = b.at(pos + 2);
    j->force_after_nN = b.at(pos + 3);
    j->energy_before_aJ = b.at(pos + 4);
    j->energy_after_aJ = b.at(pos + 5);
    pos += 6;
  }
  c.convergence_info = std::move(info);
  return c;
}

}  // namespace

unsigned processes_per_radius(const unsigned n_ranks, const std::size_t n_jobs, const unsigned requested) {
  if (requested > 0) {
    if (n_ranks % requested != 0)
      throw Error("--processes-per-radius " + std::to_string(requested) + " does not divide the " +
                  std::to_string(n_ranks) + " MPI ranks");
    return requested;
  }
  if (n_jobs >= n_ranks) return 1;
  unsigned groups = 1;
  for (unsigned g = 1; g <= n_ranks && g <= n_jobs; ++g)
    if (n_ranks % g == 0) groups = g;
  return n_ranks / groups;
}

table::ContactTable make_fe_table_distributed(const FeCalibrationSpec& spec, const std::string& resolved_config,
                                              MPI_Comm comm, const RadiusProgress& progress, const RadiusDone& done,
                                              const unsigned requested_processes_per_radius) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  std::size_t n_jobs = 0;
  for (const auto& ps : spec.pairs) n_jobs += ps.radii_nm.size();
  const int per_radius = static_cast<int>(processes_per_radius(static_cast<unsigned>(size), n_jobs, requested_processes_per_radius));
  if (size == 1) return make_fe_table(spec, resolved_config, progress, done);

  // this rank's group (the ranks sharing one radius at a time) and the group's jobs; a failure
  // is reported to every rank (and the table is not written)
  const int n_groups = size / per_radius, group = rank / per_radius;
  const bool leader = rank % per_radius == 0;
  MPI_Comm group_comm;
  MPI_Comm_split(comm, group, rank, &group_comm);
  std::vector<std::pair<int, table::RadiusCurves>> mine;
  std::string error;
  int job = 0;
  for (const auto& ps : spec.pairs)
    for (double R : ps.radii_nm) {
      if (job % n_groups == group && error.empty()) try {
          RadiusResult r = compute_radius(spec, ps, R, leader ? progress : RadiusProgress{}, group_comm);
          if (done && leader) done(ps.name, r);
          if (leader) mine.emplace_back(job, std::move(r.curves));
        } catch (const std::exception& e) {
          error = e.what();
        }
      ++job;
    }
  MPI_Comm_free(&group_comm);
  int failed = error.empty() ? 0 : 1, any_failed = 0;
  MPI_Allreduce(&failed, &any_failed, 1, MPI_INT, MPI_MAX, comm);
  if (any_failed) throw Error(error.empty() ? "fe_contact: a radius failed on another rank (see its message)" : error);

  // gather: every job's curves to rank 0, in job order
  std::vector<table::RadiusCurves> all(static_cast<std::size_t>(job));
  if (rank != 0) {
    for (const auto& [k, c] : mine) {
      const std::vector<double> b = pack(c);
      const long n = static_cast<long>(b.size()), m = static_cast<long>(c.convergence_info.size());
      MPI_Send(&n, 1, MPI_LONG, 0, 3 * k, comm);
      MPI_Send(b.data(), static_cast<int>(n), MPI_DOUBLE, 0, 3 * k + 1, comm);
      MPI_Send(&m, 1, MPI_LONG, 0, 3 * k + 2, comm);
      MPI_Send(c.convergence_info.data(), static_cast<int>(m), MPI_CHAR, 0, 3 * k + 2, comm);
    }
    return {};
  }
  for (auto& [k, c] : mine) all[static_cast<std::size_t>(k)] = std::move(c);
  for (int k = 0; k < job; ++k) {
    const int src = (k % n_groups) * per_radius;
    if (src == 0) continue;
    long n = 0, m = 0;
    MPI_Recv(&n, 1, MPI_LONG, src, 3 * k, comm, MPI_STATUS_IGNORE);
    std::vector<double> b(static_cast<std::size_t>(n));
    MPI_Recv(b.data(), static_cast<int>(n), MPI_DOUBLE, src, 3 * k + 1, comm, MPI_STATUS_IGNORE);
    MPI_Recv(&m, 1, MPI_LONG, src, 3 * k + 2, comm, MPI_STATUS_IGNORE);
    std::string info(static_cast<std::size_t>(m), '\0');
    MPI_Recv(info.data(), static_cast<int>(m), MPI_CHAR, src, 3 * k + 2, comm, MPI_STATUS_IGNORE);
    all[static_cast<std::size_t>(k)] = unpack(b, std::move(info));
  }
  // assemble exactly as the serial path does, from the gathered radii
  std::size_t next = 0;
  return make_fe_table(spec, resolved_config, {}, {}, [&](const FePairSpec&, double) { return all[next++]; });
}

}  // namespace madem::fe
