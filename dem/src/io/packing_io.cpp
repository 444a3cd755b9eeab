#include "madem/dem/io/packing_io.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

#include "madem/dem/io/sealed_file.hpp"
#include "madem/dem/neighbor/spatial_order.hpp"
#include "madem/error.hpp"
#include "madem/hdf5/h5.hpp"
#include "array_io.hpp"

namespace madem::dem {
namespace {
using namespace io_detail;

void write_records(const h5::Group& g, const std::vector<PairHistoryRecord>& recs) {
  std::vector<std::int64_t> a, b;
  std::vector<ContactHistory> h;
  for (const auto& r : recs) {
    a.push_back(r.id_i);
    b.push_back(r.id_j);
    h.push_back(r.history);
  }
  g.write_int_dataset("id_i", a, "1");
  g.write_int_dataset("id_j", b, "1");
  write_histories(g, h);
}

std::vector<PairHistoryRecord> read_records(const h5::Group& g) {
  const auto a = g.read_int_dataset("id_i", "1"), b = read_ints(g, "id_j", a.size());
  const auto h = read_histories(g, a.size());
  std::vector<PairHistoryRecord> out(a.size());
  for (std::size_t k = 0; k < a.size(); ++k) out[k] = {a[k], b[k], h[k]};
  return out;
}
}  // namespace

void write_packing(const PackingFile& p, const std::string& path) {
  h5::File file = create_sealed(path);
  const h5::Group& root = file.root();
  root.write_attribute("format", std::string("madem-packing"));
  root.write_attribute("format_version", std::string("1.2"));
  root.write_attribute("creator", p.creator.empty() ? std::string("madem-dem") : p.creator);
  write_program_provenance(root, p.input_config);
  root.write_attribute("table_file", p.table_file);
  root.write_attribute("table_sha256", p.table_sha256);
  const h5::Group box = root.create_group("box");
  box.write_attribute("length_x_nm", p.box.length_x_nm);
  box.write_attribute("length_y_nm", p.box.length_y_nm);
  box.write_attribute("substrate_height_nm", p.substrate_height_nm);
  const h5::Group pg = root.create_group("particles");
  const Particles& q = p.particles;
  pg.write_int_dataset("id", q.id, "1");
  pg.write_dataset("radius", q.radius_nm, "nm");
  pg.write_matrix("position", flatten(q.position_nm), 3, "nm");
  pg.write_matrix("velocity", flatten(q.velocity), 3, "m s-1");
  pg.write_matrix("angular_velocity", flatten(q.angular_velocity), 3, "rad ns-1");
  std::vector<double> img;
  for (const auto& i : q.image) img.insert(img.end(), {double(i.x()), double(i.y()), double(i.z())});
  pg.write_matrix("image", img, 3, "1");
  write_records(root.create_group("contacts"), p.pair_histories);
  std::vector<PairHistoryRecord> sub;
  for (std::size_t k = 0; k < p.substrate_histories.size(); ++k) sub.push_back({q.id[k], -1, p.substrate_histories[k]});
  write_records(root.create_group("substrate_contacts"), sub);
  const h5::Group st = root.create_group("statistics");
  for (const auto& [k, v] : p.statistics) st.write_attribute(k, v);
  file.commit();
}

namespace {
// Every field of a packing checked on read, every problem listed (the first 20, then a count):
// finite numbers, positive radii, unique positive ids, centres inside the periodic box and
// above the substrate, no two centres closer than half their radii's sum, finite contact
// histories whose ids name particles of the packing.
void validate_packing(const PackingFile& p, const std::string& path) {
  std::vector<std::string> problems;
  auto bad = [&](const std::string& m) { problems.push_back(m); };
  const Particles& q = p.particles;
  if (!std::isfinite(p.substrate_height_nm)) bad("box: substrate_height_nm is not finite");
  if (!(std::isfinite(p.box.length_x_nm) && std::isfinite(p.box.length_y_nm))) bad("box: lengths are not finite");
  std::unordered_map<ParticleId, std::size_t> index;
  double r_max = 0.0;
  for (std::size_t k = 0; k < q.size(); ++k) {
    const std::string who = "particle " + std::to_string(q.id[k]);
    if (q.id[k] <= 0) bad(who + ": id must be positive");
    if (!index.emplace(q.id[k], k).second) bad(who + ": duplicate id");
    if (!(std::isfinite(q.radius_nm[k]) && q.radius_nm[k] > 0.0)) bad(who + ": radius must be finite and > 0");
    const Vec3& x = q.position_nm[k];
    if (!x.allFinite()) {
      bad(who + ": position is not finite");
    } else {
      if (x.x() < 0.0 || x.x() > p.box.length_x_nm || x.y() < 0.0 || x.y() > p.box.length_y_nm)
        bad(who + ": centre outside the periodic box [0, Lx] × [0, Ly]");
      if (x.z() < p.substrate_height_nm) bad(who + ": centre below the substrate");
    }
    if (!q.velocity[k].allFinite()) bad(who + ": velocity is not finite");
    if (!q.angular_velocity[k].allFinite()) bad(who + ": angular velocity is not finite");
    if (q.image[k].z() != 0) bad(who + ": image flag in z must be 0 (z is not periodic)");
    if (std::isfinite(q.radius_nm[k])) r_max = std::max(r_max, q.radius_nm[k]);
  }
  // centres closer than half the sum of the radii (a uniform grid of cells 2 r_max wide)
  if (problems.empty() && r_max > 0.0 && q.size() > 1) {
    const double cell = 2.0 * r_max;
    const int nx = std::max(1, static_cast<int>(p.box.length_x_nm / cell)), ny = std::max(1, static_cast<int>(p.box.length_y_nm / cell));
    std::unordered_map<long long, std::vector<std::size_t>> grid;
    auto key = [&](int cx, int cy, long long cz) { return (cz * ny + cy) * nx + cx; };
    auto cell_of = [&](const Vec3& x) {
      return std::array<long long, 3>{std::min<long long>(nx - 1, static_cast<long long>(x.x() / (p.box.length_x_nm / nx))),
                                      std::min<long long>(ny - 1, static_cast<long long>(x.y() / (p.box.length_y_nm / ny))),
                                      static_cast<long long>(std::floor((x.z() - p.substrate_height_nm) / cell))};
    };
    for (std::size_t k = 0; k < q.size(); ++k) {
      const auto c = cell_of(q.position_nm[k]);
      grid[key(static_cast<int>(c[0]), static_cast<int>(c[1]), c[2])].push_back(k);
    }
    for (std::size_t k = 0; k < q.size() && problems.size() < 20; ++k) {
      const auto c = cell_of(q.position_nm[k]);
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int cx = static_cast<int>((c[0] + dx + nx) % nx), cy = static_cast<int>((c[1] + dy + ny) % ny);
            const auto it = grid.find(key(cx, cy, c[2] + dz));
            if (it == grid.end()) continue;
            for (std::size_t j : it->second)
              if (j > k && p.box.separation(q.position_nm[k], q.position_nm[j]).norm() < 0.5 * (q.radius_nm[k] + q.radius_nm[j]))
                bad("particles " + std::to_string(q.id[k]) + " and " + std::to_string(q.id[j]) +
                    ": centres closer than half the sum of their radii");
          }
    }
  }
  for (const auto& r : p.pair_histories) {
    const std::string who = "contact " + std::to_string(r.id_i) + "–" + std::to_string(r.id_j);
    if (!index.count(r.id_i) || !index.count(r.id_j)) bad(who + ": names a particle that is not in the packing");
    if (r.id_i == r.id_j) bad(who + ": a particle in contact with itself");
    if (!r.history.all_finite()) bad(who + ": history has a non-finite value");
  }
  for (std::size_t k = 0; k < p.substrate_histories.size(); ++k)
    if (!p.substrate_histories[k].all_finite())
      bad("substrate contact of particle " + std::to_string(q.id[k]) + ": history has a non-finite value");
  if (problems.empty()) return;
  std::string m = path + ": invalid packing:";
  for (std::size_t k = 0; k < problems.size() && k < 20; ++k) m += "\n  " + problems[k];
  if (problems.size() > 20) m += "\n  … and " + std::to_string(problems.size() - 20) + " more";
  throw Error(m);
}
}  // namespace

PackingFile read_packing(const std::string& path, double density) {
  const bool sealed = verify_seal(path);  // (before the HDF5 library parses anything)
  h5::File file = h5::File::open_read_only(path);
  const h5::Group& root = file.root();
  if (!root.has_attribute("format") || root.read_string_attribute("format") != "madem-packing")
    root.fail("/", "not a MADEM packing file (attribute 'format' missing or different)");
  const std::string version = root.read_string_attribute("format_version");
  if (version.rfind("1.", 0) != 0) root.fail("/", "unsupported packing format_version " + version);
  if (!sealed && version != "1.0" && version != "1.1")  // (1.2 on: sealed, sealed_file.hpp)
    root.fail("/", "a sealed packing (format " + version + ") without its seal: the file is corrupt");
  PackingFile p;
  p.input_config = root.read_string_attribute("input_config");
  p.table_file = root.read_string_attribute("table_file");
  p.table_sha256 = root.read_string_attribute("table_sha256");
  p.created_utc = root.read_string_attribute("created_utc");
  p.git_commit = root.read_string_attribute("git_commit");
  p.creator = root.read_string_attribute("creator");
  const h5::Group box = root.open_group("box");
  p.box.length_x_nm = box.read_double_attribute("length_x_nm");
  p.box.length_y_nm = box.read_double_attribute("length_y_nm");
  p.substrate_height_nm = box.read_double_attribute("substrate_height_nm");
  if (!(p.box.length_x_nm > 0.0 && p.box.length_y_nm > 0.0)) box.fail(box.path(), "box lengths must be > 0");
  const h5::Group pg = root.open_group("particles");
  const auto id = pg.read_int_dataset("id", "1");
  const auto radius = pg.read_dataset("radius", "nm");
  const auto x = unflatten(pg.read_matrix("position", 3, "nm"));
  const auto v = unflatten(pg.read_matrix("velocity", 3, "m s-1"));
  const auto w = unflatten(pg.read_matrix("angular_velocity", 3, "rad ns-1"));
  const auto img = pg.read_matrix("image", 3, "1");
  const std::size_t n = id.size();
  if (radius.size() != n || x.size() != n || v.size() != n || w.size() != n || img.size() != 3 * n)
    pg.fail(pg.path(), "particle datasets differ in length");
  for (std::size_t k = 0; k < n; ++k) {
    p.particles.add(id[k], x[k], radius[k], density);
    p.particles.velocity[k] = v[k];
    p.particles.angular_velocity[k] = w[k];
    for (int c = 0; c < 3; ++c)
      if (!(std::fabs(img[3 * k + static_cast<std::size_t>(c)]) < 1e9) || img[3 * k + static_cast<std::size_t>(c)] != std::trunc(img[3 * k + static_cast<std::size_t>(c)]))
        pg.fail(pg.path() + "/image", "particle " + std::to_string(id[k]) + ": image flags must be whole numbers");
    p.particles.image[k] = Eigen::Vector3i(int(img[3 * k]), int(img[3 * k + 1]), int(img[3 * k + 2]));
  }
  p.pair_histories = read_records(root.open_group("contacts"));
  const auto sub = read_records(root.open_group("substrate_contacts"));
  if (!sub.empty()) {
    if (sub.size() != n) root.fail("/substrate_contacts", "one record per particle expected");
    for (const auto& r : sub) p.substrate_histories.push_back(r.history);
  }
  const h5::Group st = root.open_group("statistics");
  for (const std::string& name : st.attribute_names()) p.statistics[name] = st.read_double_attribute(name);
  validate_packing(p, path);
  return p;
}

PackingFile in_spatial_order(PackingFile p) {
  const std::vector<std::size_t> order = spatial_order(p.particles);
  p.particles = permuted(p.particles, order);
  p.substrate_histories = permuted(p.substrate_histories, order);
  return p;
}

}  // namespace madem::dem
