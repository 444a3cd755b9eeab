// Protocols on a small packing: preparation reaches its relaxation criteria with a packing
// fraction near random close packing; indentation reaches the load limit, unloads to
// separation, and its energy budget closes within 0.5 %.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <map>
#include <algorithm>
#include <set>

#include "madem/dem/config/protocol_settings.hpp"
#include "madem/dem/config/run_config.hpp"
#include "madem/dem/io/packing_io.hpp"
#include "madem/dem/protocols/indent_progress.hpp"
#include "madem/dem/protocols/protocols.hpp"
#include "madem/error.hpp"
#include "madem/units.hpp"

using namespace madem;
using namespace madem::dem;
namespace fs = std::filesystem;

namespace {
const fs::path fixtures = fs::path(MADEM_TEST_FIXTURES) / "dem";

// Writes a run file into a fresh temporary directory from the small fixture, with the
// protocol section replaced. Indents run at 0.5 ps: the budget's residual is the integrator's
// O(dt²) error (150 nN indent of the small packing: 0.063 % of the indenter work at 1 ps,
// 0.014 % at 0.5 ps), and the budget tests hold it to 0.05 %.
fs::path make_run(const std::string& name, const std::string& protocol_section,
                  const std::string& table = "tables/silica_md_w7.h5") {
  const fs::path dir = fs::temp_directory_path() / ("madem_protocol_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ifstream in(fixtures / "small_prepare.yaml");
  std::stringstream text;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("prepare:", 0) == 0) break;
    if (line.rfind("table:", 0) == 0) line = "table: " + (fs::path(MADEM_SOURCE_DIR) / table).string();
    if (line.rfind("integration:", 0) == 0 && protocol_section.rfind("indent:", 0) == 0)
      line = "integration: {time_step_ps: 0.5}";
    text << line << '\n';
  }
  text << protocol_section;
  std::ofstream(dir / "run.yaml") << text.str();
  return dir / "run.yaml";
}

const fs::path& small_packing() {
  static const fs::path path = [] {
    const fs::path run = make_run("prepare", "prepare:\n  count: 150\n  box_x_nm: 100\n  box_y_nm: 100\n"
                                             "  compaction_time_ns: 15\n  output: packing.h5\n");
    const RunConfig rc = load_run_config(run.string(), "prepare");
    EXPECT_EQ(run_prepare(rc, ProtocolOptions{false}), 0);
    return run.parent_path() / "packing.h5";
  }();
  return path;
}

std::vector<std::vector<std::string>> read_csv(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}
}  // namespace

TEST(Protocols, SphereSlabVolume) {
  const double R = 3.0, V = 4.0 / 3.0 * units::pi * R * R * R;
  EXPECT_NEAR(sphere_slab_volume(0.0, R, -10, 10), V, 1e-12 * V);
  EXPECT_NEAR(sphere_slab_volume(0.0, R, 0, 10), 0.5 * V, 1e-12 * V);
  EXPECT_EQ(sphere_slab_volume(0.0, R, 5, 10), 0.0);
  // cap of height h: π h² (3R − h)/3
  const double h = 1.0;
  EXPECT_NEAR(sphere_slab_volume(0.0, R, R - h, 10), units::pi * h * h * (3 * R - h) / 3, 1e-12 * V);
}

TEST(Protocols, PrepareReachesRelaxationCriteriaNearRandomClosePacking) {
  const PackingFile p = read_packing(small_packing().string(), 2200 * 1e-9);
  ASSERT_EQ(p.particles.size(), 150u);
  EXPECT_FALSE(p.pair_histories.empty());
  int bonded = 0;
  for (const auto& h : p.pair_histories) bonded += h.history.bonded;
  EXPECT_GT(bonded, 150);  // an adhesive, bonded network
  // statistics are written as attributes; recompute independently from the particles here
  // at rest: the relaxation criterion (KE/N below the default 1e-5 aJ) recomputed from the
  // written velocities and spins, and no particle holding more than ten times that share
  // (a bound on each speed, e.g. 0.05 m/s, would test round-off: the criterion bounds the
  // mean, and at KE/N ≈ 8e-6 aJ the fastest particles move at ≈ 0.05–0.06 m/s)
  const double ke_max_aJ = 1e-5;
  double kinetic_aJ = 0.0, particle_max_aJ = 0.0;
  for (std::size_t k = 0; k < p.particles.size(); ++k) {
    EXPECT_GT(p.particles.position_nm[k].z() - p.particles.radius_nm[k], -0.5);  // on or above the substrate
    const double ke = 0.5 * p.particles.mass_fg[k] * p.particles.velocity[k].squaredNorm() +
                      0.5 * p.particles.inertia[k] * p.particles.angular_velocity[k].squaredNorm();
    kinetic_aJ += ke;
    particle_max_aJ = std::max(particle_max_aJ, ke);
  }
  EXPECT_LT(kinetic_aJ / static_cast<double>(p.particles.size()), ke_max_aJ);
  EXPECT_LT(particle_max_aJ, 10.0 * ke_max_aJ);
  double v = 0.0, z_top = 0.0;
  for (std::size_t k = 0; k < p.particles.size(); ++k) {
    v += 4.0 / 3.0 * units::pi * std::pow(p.particles.radius_nm[k], 3);
    z_top = std::max(z_top, p.particles.position_nm[k].z() + p.particles.radius_nm[k]);
  }
  // bulk estimate over the whole film (surface roughness lowers it): between 0.45 and 0.72
  const double phi_film = v / (100.0 * 100.0 * z_top);
  EXPECT_GT(phi_film, 0.45);
  EXPECT_LT(phi_film, 0.72);
}

TEST(Protocols, IndentReachesLoadUnloadsAndBudgetCloses) {
  const fs::path run = make_run("indent", "indent:\n  packing: " + small_packing().string() +
                                              "\n  velocity_m_per_s: 2.0\n  max_load_nN: 150\n"
                                              "  output_every_steps: 50\n  output_dir: out\n");
  const RunConfig rc = load_run_config(run.string(), "indent");
  ASSERT_EQ(run_indent(rc, ProtocolOptions{false}), 0);
  const fs::path out = run.parent_path() / "out";
  const auto curve = read_csv(out / "load_curve.csv");
  ASSERT_GT(curve.size(), 10u);
  double max_load = 0.0;
  for (std::size_t k = 1; k < curve.size(); ++k) max_load = std::max(max_load, std::stod(curve[k][5]));
  EXPECT_GE(max_load, 150.0);
  EXPECT_LT(max_load, 150.0 * 1.05);
  EXPECT_EQ(curve.back()[1], "unloading");
  EXPECT_EQ(std::stod(curve.back()[5]), 0.0);  // free of the packing at the end
  const auto energy = read_csv(out / "energy.csv");
  const auto& last = energy.back();
  const auto& header = energy.front();
  auto col = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    EXPECT_NE(it, header.end()) << name;
    return std::stod(last[static_cast<std::size_t>(it - header.begin())]);
  };
  const double input = col("indenter_work"), imbalance = col("imbalance");
  const double dissipated = col("sliding_dissipated") + col("rolling_dissipated") + col("twisting_dissipated") +
                            col("hysteresis_dissipated") + col("contact_damping_dissipated") + col("global_damping_dissipated");
  EXPECT_GT(input, 0.0);
  EXPECT_GT(col("sliding_dissipated"), 0.0);
  EXPECT_LT(std::fabs(imbalance), 5e-4 * input) << "imbalance " << imbalance << " aJ of " << input << " aJ (dissipated "
                                                 << dissipated << " aJ)";
  for (const char* f : {"load_curve.csv", "energy.csv", "bond_events.csv", "summary.txt"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
    EXPECT_FALSE(fs::exists(out / (std::string(f) + ".tmp"))) << f;
  }
}

// Several locations in one run: one result directory each plus locations.csv; snapshots fire
// at the requested depth (first crossing while loading, every cycle) and at the turning points;
// bond events carry the depth at which they happened; the depth-controlled cycle stops at
// its depth limit.
TEST(Protocols, IndentSeveralLocationsWithSnapshots) {
  const fs::path run = make_run("indent_locations", "indent:\n  packing: " + small_packing().string() +
                                                        "\n  velocity_m_per_s: 2.0\n  max_load_nN: 1000\n  max_depth_nm: 3.0\n"
                                                        "  locations:\n    - {x_nm: 25, y_nm: 25}\n    - {x_nm: 75, y_nm: 70}\n"
                                                        "  snapshots: {at_depths_nm: [1.5], format: lammps_dump}\n"
                                                        "  output_every_steps: 50\n  output_dir: out\n");
  const RunConfig rc = load_run_config(run.string(), "indent");
  ASSERT_EQ(run_indent(rc, ProtocolOptions{false}), 0);
  const fs::path out = run.parent_path() / "out";
  const auto table = read_csv(out / "locations.csv");
  ASSERT_EQ(table.size(), 3u);  // header + 2 locations × 1 cycle
  EXPECT_NE(table[1][1], table[2][1]) << "two different surface particles";
  for (const char* loc : {"location_01", "location_02"}) {
    const auto curve = read_csv(out / loc / "load_curve.csv");
    double max_depth = 0.0;
    for (std::size_t k = 1; k < curve.size(); ++k) max_depth = std::max(max_depth, std::stod(curve[k][4]));
    EXPECT_GE(max_depth, 3.0) << loc;
    EXPECT_LT(max_depth, 3.0 + 2.0 * 1e-3 * 2.0 + 1e-9) << loc;  // one step at 2 m/s past the limit
    const auto snaps = read_csv(out / loc / "snapshots.csv");
    ASSERT_EQ(snaps.size(), 4u) << loc;  // depth 1.5, maximum, withdrawn
    EXPECT_EQ(snaps[1][3], "depth");
    EXPECT_GE(std::stod(snaps[1][6]), 1.5);
    EXPECT_LT(std::stod(snaps[1][6]), 1.5 + 0.005);
    EXPECT_EQ(snaps[2][3], "maximum");
    EXPECT_EQ(snaps[3][3], "withdrawn");
    for (std::size_t k = 1; k < snaps.size(); ++k) {
      EXPECT_TRUE(fs::exists(out / loc / snaps[k][8])) << snaps[k][8];
      EXPECT_FALSE(fs::exists(out / loc / "snapshots" / ("snapshot_000" + snaps[k][0] + ".vtk")));  // format: lammps_dump
    }
    const auto events = read_csv(out / loc / "bond_events.csv");
    ASSERT_GT(events.size(), 1u) << loc;
    EXPECT_EQ(events[0][3], "depth_nm");
    bool indenter_bond = false;
    for (std::size_t k = 1; k < events.size(); ++k) indenter_bond |= events[k][4] == "formed" && events[k][6] == "-3";
    EXPECT_TRUE(indenter_bond) << "the indenter's first contact is a bond formation with id_j = -3";
    EXPECT_TRUE(fs::exists(out / loc / "indent.h5"));
  }
  EXPECT_FALSE(fs::exists(out / "checkpoint.h5"));
}

// Adhesion can hold particles on the withdrawn indenter indefinitely (a picked-up particle
// never lets go; with the FE table's van der Waals tail the load is non-zero up to ~7 nm of
// separation): the cycle then ends max_withdrawal_nm above first contact, and the summary says
// so. Without a limit (0) the same indent runs until the indenter is free.
TEST(Protocols, IndentWithdrawalEndsAtItsLimit) {
  auto run_with_limit = [](const std::string& name, const std::string& limit) {
    const fs::path run = make_run(name, "indent:\n  packing: " + small_packing().string() +
                                            "\n  velocity_m_per_s: 2.0\n  max_load_nN: 150\n  radius_nm: 12\n"
                                            "  x_nm: 25\n  y_nm: 25\n  max_withdrawal_nm: " + limit +
                                            "\n  output_every_steps: 50\n  output_dir: out\n",
                                  "tables/silica_fe_w7.h5");
    EXPECT_EQ(run_indent(load_run_config(run.string(), "indent"), ProtocolOptions{false}), 0);
    std::ifstream in(run.parent_path() / "out" / "summary.txt");
    std::string line, cycle;
    while (std::getline(in, line))
      if (line.rfind("cycle 1:", 0) == 0) cycle = line;
    const auto at = cycle.find("at depth ");
    EXPECT_NE(at, std::string::npos) << cycle;
    return std::make_pair(cycle, at == std::string::npos ? 0.0 : std::stod(cycle.substr(at + 9)));
  };
  const auto [free_line, release] = run_with_limit("indent_free", "0");
  EXPECT_NE(free_line.find("released at depth"), std::string::npos) << free_line;
  ASSERT_LT(release, -1.0) << "the fixture must interact beyond the limit tried below";
  const auto [held_line, stopped] = run_with_limit("indent_limit", "1.0");
  EXPECT_NE(held_line.find("withdrawal stopped at its limit"), std::string::npos) << held_line;
  EXPECT_LE(stopped, -1.0);
  EXPECT_GT(stopped, -1.0 - 2.0 * 1e-3 * 2.0) << "within one step at 2 m/s of the limit";
}

// The progress line's withdrawal estimate (protocols/indent_progress.hpp): 0 at the turn, 0.9 back
// at the first-contact height, the rest linear to the limit (or x / (x + depth at the turn)
// without one); it only grows along the withdrawal and stays below 1 until the cycle has ended.
// (It used to be the time since the turn over the loading time, capped at 1: a withdrawal longer
// than the loading showed "100 %, ETA 0 s" for the rest of it.)
TEST(Protocols, WithdrawalProgressGrowsAndStaysBelowOne) {
  EXPECT_DOUBLE_EQ(withdrawal_fraction(9.0, 9.0, 30.0), 0.0);
  EXPECT_DOUBLE_EQ(withdrawal_fraction(9.0, 4.5, 30.0), 0.45);
  EXPECT_DOUBLE_EQ(withdrawal_fraction(9.0, 0.0, 30.0), 0.9);
  EXPECT_DOUBLE_EQ(withdrawal_fraction(9.0, -15.0, 30.0), 0.95);
  EXPECT_DOUBLE_EQ(withdrawal_fraction(9.0, -9.0, 0.0), 0.95);
  EXPECT_LT(withdrawal_fraction(9.0, -30.0, 30.0), 1.0);
  EXPECT_LT(withdrawal_fraction(9.0, -1e6, 0.0), 1.0);
  for (const double limit : {0.0, 1.0, 30.0}) {
    double before = -1.0;
    for (double depth = 9.0; depth >= -40.0; depth -= 0.01) {
      const double f = withdrawal_fraction(9.0, depth, limit);
      ASSERT_GE(f, before) << "limit " << limit << ", depth " << depth;
      ASSERT_LT(f, 1.0);
      before = f;
    }
  }
}

// Diameter distributions of `prepare`: sample mean and standard deviation of 20000 draws
// against the requested ones (standard error of the mean 0.02 nm, of the sd ~1 %), the
// truncation at 3 sd, and the empirical distribution of a diameter file.
TEST(Protocols, DiameterDistributions) {
  auto stats = [](const std::vector<double>& d) {
    double m = 0.0, v = 0.0;
    for (double x : d) m += x / static_cast<double>(d.size());
    for (double x : d) v += (x - m) * (x - m) / static_cast<double>(d.size() - 1);
    return std::make_pair(m, std::sqrt(v));
  };
  for (const std::string dist : {"normal", "lognormal"}) {
    const fs::path run = make_run("diam_" + dist, "prepare:\n  count: 20000\n  diameter_distribution: " + dist +
                                                      "\n  diameter_mean_nm: 20\n  diameter_std_nm: 3\n  output: p.h5\n");
    const auto d = draw_particle_diameters(load_run_config(run.string(), "prepare"));
    ASSERT_EQ(d.size(), 20000u);
    const auto [m, sd] = stats(d);
    // truncation at 3 sd lowers the sd by 1.4 % (normal); the mean stays within 4 standard errors
    EXPECT_NEAR(m, 20.0, 0.1) << dist;
    EXPECT_NEAR(sd, 3.0 * (dist == "normal" ? 0.9865 : 1.0), 0.08) << dist;
    const double lo = *std::min_element(d.begin(), d.end()), hi = *std::max_element(d.begin(), d.end());
    if (dist == "normal") {
      EXPECT_GE(lo, 11.0);
      EXPECT_LE(hi, 29.0);
    } else {
      EXPECT_GT(lo, 0.0);
      EXPECT_GT(hi - 20.0, 20.0 - lo) << "log-normal is skewed to large diameters";
    }
  }
  const fs::path run = make_run("diam_file", "prepare:\n  count: 3000\n  diameter_distribution: file\n"
                                             "  diameter_file: sizes.txt\n  output: p.h5\n");
  std::ofstream(run.parent_path() / "sizes.txt") << "# measured\n15.0\n20.0  # two\n\n25.0\n";
  const auto d = draw_particle_diameters(load_run_config(run.string(), "prepare"));
  std::map<double, int> counts;
  for (double x : d) ++counts[x];
  ASSERT_EQ(counts.size(), 3u);
  for (const auto& [x, n] : counts) EXPECT_NEAR(n, 1000, 100) << x;  // 3.3 binomial sd
  std::ofstream(run.parent_path() / "sizes.txt") << "15.0\nabc\n";
  try {
    (void)draw_particle_diameters(load_run_config(run.string(), "prepare"));
    ADD_FAILURE() << "a bad line was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("sizes.txt:2: not a number"), std::string::npos) << e.what();
  }
}

namespace {
// The last row of energy.csv as name → value.
std::map<std::string, double> final_energy(const fs::path& dir) {
  const auto rows = read_csv(dir / "energy.csv");
  std::map<std::string, double> out;
  for (std::size_t k = 0; k < rows.front().size(); ++k) out[rows.front()[k]] = std::stod(rows.back()[k]);
  return out;
}
// Rows of a CSV as maps header → cell.
std::vector<std::map<std::string, std::string>> csv_records(const fs::path& p) {
  const auto rows = read_csv(p);
  std::vector<std::map<std::string, std::string>> out;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    std::map<std::string, std::string> m;
    for (std::size_t k = 0; k < rows[0].size() && k < rows[r].size(); ++k) m[rows[0][k]] = rows[r][k];
    out.push_back(m);
  }
  return out;
}
}  // namespace

// A packing read without contact histories: the ~all contacts that overlap at step 0 are put on
// their branches, not booked as jump-ins (that energy is in the initial content): the budget of
// the indent closes to 0.05 % of the indenter work, as with the histories.
TEST(Protocols, IndentBudgetClosesWithAndWithoutContactHistories) {
  PackingFile pf = read_packing(small_packing().string(), 2200 * 1e-9);
  ASSERT_FALSE(pf.pair_histories.empty());
  pf.pair_histories.clear();
  pf.substrate_histories.clear();
  const fs::path bare = small_packing().parent_path() / "packing_without_histories.h5";
  write_packing(pf, bare.string());
  for (const fs::path& packing : {small_packing(), bare}) {
    const std::string name = packing == bare ? "budget_bare" : "budget_histories";
    const fs::path run = make_run(name, "indent:\n  packing: " + packing.string() +
                                            "\n  velocity_m_per_s: 2.0\n  max_load_nN: 150\n"
                                            "  output_every_steps: 50\n  output_dir: out\n");
    ASSERT_EQ(run_indent(load_run_config(run.string(), "indent"), ProtocolOptions{false}), 0);
    auto e = final_energy(run.parent_path() / "out");
    ASSERT_GT(e["indenter_work"], 0.0);
    EXPECT_LT(std::fabs(e["imbalance"]), 5e-4 * e["indenter_work"])
        << name << ": imbalance " << e["imbalance"] << " aJ of " << e["indenter_work"] << " aJ";
  }
}

// First touch at the protocol level: the particle the indenter bonds to first (bond_events.csv,
// id_j = −3) is the one the location was resolved to, and the outputs say how it was chosen.
// Random spots: as many as asked, distinct, with their spread in locations_summary.csv.
TEST(Protocols, IndentFirstTouchAndRandomSpots) {
  const fs::path run = make_run("indent_random", "indent:\n  packing: " + small_packing().string() +
                                                     "\n  velocity_m_per_s: 2.0\n  max_load_nN: 100\n"
                                                     "  locations: {random: 3, seed: 5, min_distance_nm: 20}\n"
                                                     "  measure_depths_nm: [0.5, 1]\n"
                                                     "  snapshots: {at_turning_points: false}\n"
                                                     "  output_every_steps: 50\n  output_dir: out\n");
  ASSERT_EQ(run_indent(load_run_config(run.string(), "indent"), ProtocolOptions{false}), 0);
  const fs::path out = run.parent_path() / "out";
  const auto rows = csv_records(out / "locations.csv");
  ASSERT_EQ(rows.size(), 3u);
  std::set<std::string> ids;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto& r = rows[k];
    ids.insert(r.at("particle_id"));
    EXPECT_EQ(r.at("first_touched_id"), r.at("particle_id")) << "a first-touch spot is centred on what it touches first";
    char loc[32];
    std::snprintf(loc, sizeof loc, "location_%02zu", k + 1);
    std::string first_bond;
    for (const auto& ev : csv_records(out / loc / "bond_events.csv"))
      if (ev.at("event") == "formed" && ev.at("id_j") == "-3") {
        first_bond = ev.at("id_i");
        break;
      }
    EXPECT_EQ(first_bond, r.at("particle_id")) << loc << ": the tip bonds first to the target";
    const double l1 = std::stod(r.at("load_at_0.5nm_nN")), l2 = std::stod(r.at("load_at_1nm_nN"));
    EXPECT_TRUE(std::isfinite(l1) && std::isfinite(l2)) << loc;
    // the measure at 1 nm against the sampled curve: between the loads of the rows around it
    const auto curve = csv_records(out / loc / "load_curve.csv");
    for (std::size_t c = 1; c < curve.size(); ++c)
      if (std::stod(curve[c].at("depth_nm")) >= 1.0) {
        const double a = std::stod(curve[c - 1].at("load_nN")), b = std::stod(curve[c].at("load_nN"));
        EXPECT_GE(l2, std::min(a, b) - 2.0) << loc;
        EXPECT_LE(l2, std::max(a, b) + 2.0) << loc;
        break;
      }
  }
  EXPECT_EQ(ids.size(), 3u);
  bool has_depth_row = false;
  for (const auto& r : csv_records(out / "locations_summary.csv"))
    if (r.at("measure") == "max_depth_nm") {
      has_depth_row = true;
      EXPECT_EQ(r.at("n"), "3");
      EXPECT_LE(std::stod(r.at("min")), std::stod(r.at("median")));
      EXPECT_LE(std::stod(r.at("median")), std::stod(r.at("max")));
    }
  EXPECT_TRUE(has_depth_row);
}

// relaxation.friction: none (the default) leaves no tangential spring loaded in the packing;
// production keeps the preload built while the packing settles.
TEST(Protocols, RelaxationFrictionOption) {
  const PackingFile none = read_packing(small_packing().string(), 2200 * 1e-9);
  double stored_none = 0.0;
  for (const auto& r : none.pair_histories) stored_none += r.history.stored_sliding + r.history.stored_rolling;
  EXPECT_EQ(stored_none, 0.0);
  EXPECT_EQ(none.statistics.at("relaxation_friction_production"), 0.0);
  const fs::path run = make_run("prepare_production", "prepare:\n  count: 150\n  box_x_nm: 100\n  box_y_nm: 100\n"
                                                      "  compaction_time_ns: 15\n  relaxation: {friction: production}\n"
                                                      "  output: packing.h5\n");
  ASSERT_EQ(run_prepare(load_run_config(run.string(), "prepare"), ProtocolOptions{false}), 0);
  const PackingFile prod = read_packing((run.parent_path() / "packing.h5").string(), 2200 * 1e-9);
  double stored_prod = 0.0;
  std::size_t loaded = 0;
  for (const auto& r : prod.pair_histories) {
    stored_prod += r.history.stored_sliding + r.history.stored_rolling;
    loaded += r.history.sliding_force.norm() > 0.0;
  }
  EXPECT_GT(stored_prod, 0.0);
  EXPECT_GT(loaded, prod.pair_histories.size() / 2);
  EXPECT_EQ(prod.statistics.at("relaxation_friction_production"), 1.0);
  EXPECT_GT(prod.statistics.at("sliding_force_median_nN"), 0.0);
}

// The contact section's slip_lever_arms reaches the contact models; -o is recorded in the
// resolved configuration that every output carries.
TEST(Protocols, SlipLeverArmsKeyAndOutputOverrideInProvenance) {
  fs::path run = make_run("slip_key", "indent:\n  packing: " + small_packing().string() + "\n  output_dir: out\n");
  std::string text;
  {
    std::ifstream in(run);
    std::stringstream ss;
    ss << in.rdbuf();
    text = ss.str();
  }
  const auto at = text.find("particle_particle:");
  ASSERT_NE(at, std::string::npos);
  const auto brace = text.find('{', at);
  ASSERT_NE(brace, std::string::npos) << "the fixture's contact sections are flow mappings";
  text.insert(brace + 1, "slip_lever_arms: full_radius, ");
  std::ofstream(run) << text;
  RunConfig rc = load_run_config(run.string(), "indent");
  EXPECT_TRUE(rc.particle_particle.full_radius_slip);
  EXPECT_FALSE(rc.particle_substrate.full_radius_slip);
  const std::string moved = (run.parent_path() / "moved_here").string();
  override_protocol_key(rc, "indent", "output_dir", moved);
  EXPECT_NE(rc.resolved_yaml.find(moved), std::string::npos);
  EXPECT_EQ(read_indent_settings(rc).output_dir, moved);
}

// A file name with a line break stays on its header line in every CSV (escaped): the lines
// before the column header all start with '#'.
TEST(Protocols, FileNameWithANewlineStaysInTheHeader) {
  const fs::path odd = small_packing().parent_path() / "pack\nwith a line break.h5";
  fs::copy_file(small_packing(), odd, fs::copy_options::overwrite_existing);
  std::string section = "indent:\n  packing: \"" + small_packing().parent_path().string() +
                        "/pack\\nwith a line break.h5\"\n  velocity_m_per_s: 4.0\n  max_load_nN: 50\n  output_dir: out\n";
  const fs::path run = make_run("newline_name", section);
  ASSERT_EQ(run_indent(load_run_config(run.string(), "indent"), ProtocolOptions{false}), 0);
  std::ifstream in(run.parent_path() / "out" / "load_curve.csv");
  std::string line;
  int header_lines = 0;
  while (std::getline(in, line) && line.rfind("cycle,", 0) != 0) {
    EXPECT_EQ(line.rfind('#', 0), 0u) << "a bare line before the column header: " << line;
    ++header_lines;
  }
  EXPECT_EQ(line.rfind("cycle,phase,", 0), 0u);
  EXPECT_GE(header_lines, 4);
}
