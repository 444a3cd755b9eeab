#include "madem_fe/parallel_radii.h"

#include <algorithm>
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

std::vector<int> assign_jobs(const std::vector<RadiusJob>& jobs, int n_groups) {
  // cost ∝ cells ∝ R* / (cell size)  (the fine zone grows with √(R δ_max), the rest is graded)
  std::vector<std::size_t> order(jobs.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  auto cost = [&](std::size_t k) { return jobs[k].radius_nm / jobs[k].cell_factor; };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return cost(a) > cost(b); });
  std::vector<double> load(static_cast<std::size_t>(n_groups), 0.0);
  std::vector<int> owner(jobs.size(), 0);
  for (std::size_t k : order) {
    const auto g = static_cast<std::size_t>(std::min_element(load.begin(), load.end()) - load.begin());
    owner[k] = static_cast<int>(g);
    load[g] += cost(k);
  }
  return owner;
}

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
  std::size_t n_jobs = 0;  // of the first batch: the spec's radii (and their coarse runs)
  for (const auto& ps : spec.pairs) n_jobs += ps.radii_nm.size() * (spec.error_bars.enabled ? 2 : 1);
  const int per_radius = static_cast<int>(processes_per_radius(static_cast<unsigned>(size), n_jobs, requested_processes_per_radius));
  if (size == 1) return make_fe_table(spec, resolved_config, progress, done);

  // this rank's group (the ranks sharing one radius at a time); a batch's jobs go to the groups
  // by assign_jobs; a failure is reported to every rank (and the table is not written)
  const int n_groups = size / per_radius, group = rank / per_radius;
  const bool leader = rank % per_radius == 0;
  MPI_Comm group_comm;
  MPI_Comm_split(comm, group, rank, &group_comm);
  // every rank gets every batch's results (each decides the next batch, the same way)
  const RadiusRunner run = [&](const std::vector<RadiusJob>& jobs) {
    std::vector<std::pair<int, table::RadiusCurves>> mine;
    std::string error;
    const int n = static_cast<int>(jobs.size());
    const std::vector<int> owner = assign_jobs(jobs, n_groups);
    for (int k = 0; k < n; ++k) {
      if (owner[static_cast<std::size_t>(k)] != group || !error.empty()) continue;
      const RadiusJob& j = jobs[static_cast<std::size_t>(k)];
      try {
        RadiusResult r = compute_radius(spec, spec.pairs.at(j.pair), j.radius_nm, leader ? progress : RadiusProgress{},
                                        group_comm, j.cell_factor);
        if (done && leader) done(j, r);
        if (leader) mine.emplace_back(k, std::move(r.curves));
      } catch (const std::exception& e) {
        error = e.what();
      }
    }
    int failed = error.empty() ? 0 : 1, any_failed = 0;
    MPI_Allreduce(&failed, &any_failed, 1, MPI_INT, MPI_MAX, comm);
    if (any_failed) throw Error(error.empty() ? "fe_contact: a radius failed on another rank (see its message)" : error);

    // every job's curves, from the leader of the group that computed it, to every rank
    std::vector<table::RadiusCurves> all(static_cast<std::size_t>(n));
    for (auto& [k, c] : mine) all[static_cast<std::size_t>(k)] = std::move(c);
    for (int k = 0; k < n; ++k) {
      const int src = owner[static_cast<std::size_t>(k)] * per_radius;
      std::vector<double> b;
      std::string info;
      if (rank == src) {
        b = pack(all[static_cast<std::size_t>(k)]);
        info = all[static_cast<std::size_t>(k)].convergence_info;
      }
      long len[2] = {static_cast<long>(b.size()), static_cast<long>(info.size())};
      MPI_Bcast(len, 2, MPI_LONG, src, comm);
      b.resize(static_cast<std::size_t>(len[0]));
      info.resize(static_cast<std::size_t>(len[1]));
      MPI_Bcast(b.data(), static_cast<int>(len[0]), MPI_DOUBLE, src, comm);
      MPI_Bcast(info.data(), static_cast<int>(len[1]), MPI_CHAR, src, comm);
      if (rank != src) all[static_cast<std::size_t>(k)] = unpack(b, std::move(info));
    }
    return all;
  };
  try {
    table::ContactTable t = make_fe_table(spec, resolved_config, run);
    MPI_Comm_free(&group_comm);
    return rank == 0 ? t : table::ContactTable{};
  } catch (...) {
    MPI_Comm_free(&group_comm);
    throw;
  }
}

}  // namespace madem::fe
