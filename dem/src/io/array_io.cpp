#include "array_io.hpp"

#include "madem/table/table_io.hpp"

namespace madem::dem::io_detail {

namespace {
void require_length(const h5::Group& g, const std::string& name, std::size_t got, std::size_t n) {
  if (got != n) g.fail(g.child_path(name), std::to_string(got) + " values, expected " + std::to_string(n));
}
}  // namespace

void write_program_provenance(const h5::Group& root, const std::string& input_config) {
  root.write_attribute("creator_version", table::madem_version());
  root.write_attribute("git_commit", table::madem_git_commit());
  root.write_attribute("created_utc", table::current_utc_iso8601());
  root.write_attribute("input_config", input_config);
}

std::vector<double> read_reals(const h5::Group& g, const std::string& name, const std::string& unit, std::size_t n) {
  auto v = g.read_dataset(name, unit);
  require_length(g, name, v.size(), n);
  return v;
}

std::vector<std::int64_t> read_ints(const h5::Group& g, const std::string& name, std::size_t n) {
  auto v = g.read_int_dataset(name, "1");
  require_length(g, name, v.size(), n);
  return v;
}

std::vector<double> flatten(const std::vector<Vec3>& v) {
  std::vector<double> f;
  f.reserve(3 * v.size());
  for (const Vec3& x : v) f.insert(f.end(), {x.x(), x.y(), x.z()});
  return f;
}

std::vector<Vec3> unflatten(const std::vector<double>& f) {
  std::vector<Vec3> v(f.size() / 3);
  for (std::size_t k = 0; k < v.size(); ++k) v[k] = Vec3(f[3 * k], f[3 * k + 1], f[3 * k + 2]);
  return v;
}

void write_vec3(const h5::Group& g, const std::string& name, const std::vector<Vec3>& v, const std::string& unit) {
  g.write_matrix(name, flatten(v), 3, unit);
}

std::vector<Vec3> read_vec3(const h5::Group& g, const std::string& name, const std::string& unit, std::size_t n) {
  std::vector<Vec3> v = unflatten(g.read_matrix(name, 3, unit));
  if (v.size() != n) g.fail(g.child_path(name), std::to_string(v.size()) + " rows, expected " + std::to_string(n));
  return v;
}

namespace {
std::vector<std::int64_t> flags(const std::vector<ContactHistory>& h, bool ContactHistory::*field) {
  std::vector<std::int64_t> out;
  out.reserve(h.size());
  for (const auto& x : h) out.push_back(x.*field ? 1 : 0);
  return out;
}
std::vector<double> reals(const std::vector<ContactHistory>& h, double ContactHistory::*field) {
  std::vector<double> out;
  out.reserve(h.size());
  for (const auto& x : h) out.push_back(x.*field);
  return out;
}
std::vector<Vec3> vecs(const std::vector<ContactHistory>& h, Vec3 ContactHistory::*field) {
  std::vector<Vec3> out;
  out.reserve(h.size());
  for (const auto& x : h) out.push_back(x.*field);
  return out;
}
}  // namespace

void write_histories(const h5::Group& g, const std::vector<ContactHistory>& h) {
  g.write_int_dataset("bonded", flags(h, &ContactHistory::bonded), "1");
  write_vec3(g, "sliding_force", vecs(h, &ContactHistory::sliding_force), "nN");
  write_vec3(g, "rolling_displacement", vecs(h, &ContactHistory::rolling_displacement), "nm");
  g.write_dataset("twist_angle", reals(h, &ContactHistory::twist_angle), "rad");
  std::vector<Vec3> stored;
  for (const auto& x : h) stored.emplace_back(x.stored_sliding, x.stored_rolling, x.stored_twisting);
  write_vec3(g, "stored", stored, "aJ");
  g.write_int_dataset("slipping", flags(h, &ContactHistory::slipping), "1");
  g.write_int_dataset("compressive", flags(h, &ContactHistory::compressive), "1");
  g.write_int_dataset("has_previous", flags(h, &ContactHistory::has_previous), "1");
  g.write_dataset("previous_approach", reals(h, &ContactHistory::previous_approach_nm), "nm");
  g.write_dataset("previous_normal_force", reals(h, &ContactHistory::previous_normal_force_nN), "nN");
  g.write_dataset("previous_normal_energy", reals(h, &ContactHistory::previous_normal_energy_aJ), "aJ");
}

std::vector<ContactHistory> read_histories(const h5::Group& g, std::size_t n) {
  std::vector<ContactHistory> h(n);
  auto ints = [&](const std::string& name, bool ContactHistory::*field) {
    const auto v = read_ints(g, name, n);
    for (std::size_t k = 0; k < n; ++k) {
      if (v[k] != 0 && v[k] != 1)
        g.fail(g.path() + "/" + name, "record " + std::to_string(k) + ": a flag must be 0 or 1, not " + std::to_string(v[k]));
      h[k].*field = v[k] != 0;
    }
  };
  auto real = [&](const std::string& name, const std::string& unit, double ContactHistory::*field) {
    const auto v = read_reals(g, name, unit, n);
    for (std::size_t k = 0; k < n; ++k) h[k].*field = v[k];
  };
  ints("bonded", &ContactHistory::bonded);
  const auto fs = read_vec3(g, "sliding_force", "nN", n), xr = read_vec3(g, "rolling_displacement", "nm", n);
  const auto st = read_vec3(g, "stored", "aJ", n);
  real("twist_angle", "rad", &ContactHistory::twist_angle);
  for (std::size_t k = 0; k < n; ++k) {
    h[k].sliding_force = fs[k];
    h[k].rolling_displacement = xr[k];
    h[k].stored_sliding = st[k].x();
    h[k].stored_rolling = st[k].y();
    h[k].stored_twisting = st[k].z();
  }
  if (g.has_child("has_previous")) {
    ints("slipping", &ContactHistory::slipping);
    ints("compressive", &ContactHistory::compressive);
    ints("has_previous", &ContactHistory::has_previous);
    real("previous_approach", "nm", &ContactHistory::previous_approach_nm);
    real("previous_normal_force", "nN", &ContactHistory::previous_normal_force_nN);
    real("previous_normal_energy", "aJ", &ContactHistory::previous_normal_energy_aJ);
  }
  return h;
}

}  // namespace madem::dem::io_detail
