#include "madem/dem/io/packing_io.hpp"

#include <cmath>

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
  h5::File file = h5::File::create(path);
  const h5::Group& root = file.root();
  root.write_attribute("format", std::string("madem-packing"));
  root.write_attribute("format_version", std::string("1.1"));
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

PackingFile read_packing(const std::string& path, double density) {
  h5::File file = h5::File::open_read_only(path);
  const h5::Group& root = file.root();
  if (!root.has_attribute("format") || root.read_string_attribute("format") != "madem-packing")
    root.fail("/", "not a MADEM packing file (attribute 'format' missing or different)");
  const std::string version = root.read_string_attribute("format_version");
  if (version.rfind("1.", 0) != 0) root.fail("/", "unsupported packing format_version " + version);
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
    if (!(radius[k] > 0.0) || !x[k].allFinite()) pg.fail(pg.path(), "particle " + std::to_string(id[k]) + " has a bad radius or position");
    p.particles.add(id[k], x[k], radius[k], density);
    p.particles.velocity[k] = v[k];
    p.particles.angular_velocity[k] = w[k];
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
  return p;
}

PackingFile in_spatial_order(PackingFile p) {
  const std::vector<std::size_t> order = spatial_order(p.particles);
  p.particles = permuted(p.particles, order);
  p.substrate_histories = permuted(p.substrate_histories, order);
  return p;
}

}  // namespace madem::dem
