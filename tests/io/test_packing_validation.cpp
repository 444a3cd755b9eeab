// Packings are validated on read, field by field, every problem named with the particle (or
// contact) and the field: corrupt copies of the small fixture packing, one defect each, and one
// with several (all listed at once). The intact fixture reads.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <string>

#include "madem/dem/io/packing_io.hpp"
#include "madem/error.hpp"

using namespace madem;
using namespace madem::dem;
namespace fs = std::filesystem;

namespace {
constexpr double density = 2200e-9;
const fs::path fixture = fs::path(MADEM_TEST_FIXTURES) / "dem" / "small_packing.h5";

std::string error_of(const std::function<void(PackingFile&)>& corrupt) {
  PackingFile p = read_packing(fixture.string(), density);
  corrupt(p);
  const fs::path out = fs::temp_directory_path() / ("madem_bad_packing_" + std::to_string(::getpid()) + ".h5");
  write_packing(p, out.string());
  try {
    (void)read_packing(out.string(), density);
  } catch (const Error& e) {
    fs::remove(out);
    return e.what();
  }
  fs::remove(out);
  return "(accepted)";
}
}  // namespace

TEST(PackingValidation, IntactFixtureReads) {
  const PackingFile p = read_packing(fixture.string(), density);
  EXPECT_GT(p.particles.size(), 100u);
}

TEST(PackingValidation, EachDefectIsNamed) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    const char* what;
    std::function<void(PackingFile&)> corrupt;
    std::string expected;
  };
  const std::vector<Case> cases{
      {"duplicate id", [](PackingFile& p) { p.particles.id[5] = p.particles.id[4]; }, ": duplicate id"},
      {"two centres at one point",
       [](PackingFile& p) { p.particles.position_nm[7] = p.particles.position_nm[3]; },
       ": centres closer than half the sum of their radii"},
      {"outside the box", [](PackingFile& p) { p.particles.position_nm[2].x() = p.box.length_x_nm + 5.0; },
       ": centre outside the periodic box"},
      {"below the substrate", [](PackingFile& p) { p.particles.position_nm[2].z() = p.substrate_height_nm - 3.0; },
       ": centre below the substrate"},
      {"NaN velocity", [nan](PackingFile& p) { p.particles.velocity[9].y() = nan; }, ": velocity is not finite"},
      {"NaN spin", [nan](PackingFile& p) { p.particles.angular_velocity[9].z() = nan; }, ": angular velocity is not finite"},
      {"negative radius", [](PackingFile& p) { p.particles.radius_nm[1] = -1.0; }, ": radius must be finite and > 0"},
      {"z image", [](PackingFile& p) { p.particles.image[3].z() = 2; }, ": image flag in z must be 0"},
      {"NaN contact history", [nan](PackingFile& p) { p.pair_histories.at(0).history.previous_normal_force_nN = nan; },
       ": history has a non-finite value"},
      {"contact with an unknown particle", [](PackingFile& p) { p.pair_histories.at(0).id_j = 999999; },
       "999999: names a particle that is not in the packing"},
  };
  for (const Case& c : cases) {
    const std::string m = error_of(c.corrupt);
    EXPECT_NE(m.find("invalid packing"), std::string::npos) << c.what << ": " << m;
    EXPECT_NE(m.find(c.expected), std::string::npos) << c.what << ": " << m;
  }
  // the particle is named: particle 3's duplicate of particle 4's centre
  const PackingFile p = read_packing(fixture.string(), density);
  EXPECT_NE(error_of([](PackingFile& q) { q.particles.velocity[9].y() = std::nan(""); }).find(
                "particle " + std::to_string(p.particles.id[9]) + ": velocity"),
            std::string::npos);
}

TEST(PackingValidation, AllProblemsAtOnce) {
  const std::string m = error_of([](PackingFile& p) {
    p.particles.velocity[1].x() = std::nan("");
    p.particles.position_nm[2].z() = p.substrate_height_nm - 3.0;
    p.particles.radius_nm[3] = 0.0;
  });
  EXPECT_NE(m.find("velocity is not finite"), std::string::npos) << m;
  EXPECT_NE(m.find("below the substrate"), std::string::npos) << m;
  EXPECT_NE(m.find("radius must be finite"), std::string::npos) << m;
}

// The digest behind the tables' provenance and the checkpoints' seals, against FIPS 180-4's
// examples (and the million-'a' message of its test suite, which crosses many blocks), and a
// file's digest after a skipped header equal to the digest of the rest.
TEST(Sha256, KnownDigests) {
  using madem::dem::sha256_of_bytes;
  EXPECT_EQ(sha256_of_bytes(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_of_bytes("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_of_bytes("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_of_bytes(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  const std::filesystem::path file = std::filesystem::temp_directory_path() / ("madem_sha256_" + std::to_string(getpid()));
  {
    std::ofstream out(file, std::ios::binary);
    out << std::string(512, 'x') << std::string(70000, 'a') << "abc";  // (past the reader's 64 kB buffer)
  }
  EXPECT_EQ(madem::dem::sha256_of_file(file.string(), 512), sha256_of_bytes(std::string(70000, 'a') + "abc"));
  EXPECT_EQ(madem::dem::sha256_of_file(file.string()), sha256_of_bytes(std::string(512, 'x') + std::string(70000, 'a') + "abc"));
  std::filesystem::remove(file);
}

// A packing is written sealed (format 1.2): read back as written; one byte changed anywhere
// after the seal — here a letter of a text attribute — or the seal
// removed is refused naming the file; the unsealed 1.1 fixture is still read.
TEST(PackingValidation, SealedOnWriteChangedBytesRefused) {
  const PackingFile p = read_packing(fixture.string(), density);
  const fs::path out = fs::temp_directory_path() / ("madem_sealed_packing_" + std::to_string(::getpid()) + ".h5");
  write_packing(p, out.string());
  EXPECT_EQ(read_packing(out.string(), density).particles.size(), p.particles.size());
  std::string bytes;
  {
    std::ifstream in(out, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  ASSERT_EQ(bytes.compare(0, 13, "MADEM-SHA256 "), 0) << "not sealed";
  const std::size_t at = bytes.find("madem-packing");  // (the format attribute's text)
  ASSERT_NE(at, std::string::npos);
  auto read_back = [&](const std::string& b) {
    std::ofstream(out, std::ios::binary | std::ios::trunc) << b;
    try {
      (void)read_packing(out.string(), density);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  std::string changed = bytes;
  changed[at] = 'M';
  const std::string e1 = read_back(changed);
  EXPECT_NE(e1.find("its SHA-256 seal does not match"), std::string::npos) << e1;
  EXPECT_NE(e1.find(out.string()), std::string::npos) << e1;
  std::string padding = bytes;  // (a byte of the user block after the seal's text: HDF5 skips it)
  padding[300] = 'x';
  const std::string e3 = read_back(padding);
  EXPECT_NE(e3.find("its SHA-256 seal does not match"), std::string::npos) << e3;
  std::string unsealed = bytes;
  std::fill(unsealed.begin(), unsealed.begin() + 512, '\0');
  const std::string e2 = read_back(unsealed);
  EXPECT_NE(e2.find("without its seal"), std::string::npos) << e2;
  fs::remove(out);
}
