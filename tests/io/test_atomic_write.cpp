// The one write path (madem/io/atomic_file.hpp, h5::File::create/commit): a link planted at the
// old predictable temporary name is not followed; a write that fails (file-size limit as the
// injected fault: write(2) fails with EFBIG, as it fails with ENOSPC on a full disk) throws with
// the file and the reason, leaves no temporary, and leaves the previous file intact.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "madem/error.hpp"
#include "madem/hdf5/h5.hpp"
#include "madem/io/atomic_file.hpp"
#include "madem/io/output_claim.hpp"

using namespace madem;
namespace fs = std::filesystem;

namespace {
fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("madem_atomic_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
std::vector<std::string> entries(const fs::path& d) {
  std::vector<std::string> n;
  for (const auto& e : fs::directory_iterator(d)) n.push_back(e.path().filename().string());
  std::sort(n.begin(), n.end());
  return n;
}
// Limits the size of files this process writes (restored on scope exit); SIGXFSZ ignored, so
// the write returns EFBIG instead of killing the process.
struct FileSizeLimit {
  rlimit old{};
  void (*old_handler)(int);
  explicit FileSizeLimit(rlim_t bytes) {
    getrlimit(RLIMIT_FSIZE, &old);
    old_handler = std::signal(SIGXFSZ, SIG_IGN);
    rlimit r = old;
    r.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &r);
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &old);
    std::signal(SIGXFSZ, old_handler);
  }
};
}  // namespace

TEST(AtomicWrite, TextDoesNotFollowALinkAtTheTemporaryName) {
  const fs::path d = fresh_dir("link");
  std::ofstream(d / "victim") << "keep me";
  fs::create_symlink(d / "victim", d / "out.csv.tmp");
  io::write_atomically((d / "out.csv").string(), "a,b\n1,2\n");
  EXPECT_EQ(read(d / "victim"), "keep me");
  EXPECT_FALSE(fs::is_symlink(d / "out.csv"));
  EXPECT_EQ(read(d / "out.csv"), "a,b\n1,2\n");
  EXPECT_EQ(entries(d), (std::vector<std::string>{"out.csv", "out.csv.tmp", "victim"})) << "no stray temporary";
}

TEST(AtomicWrite, HDF5DoesNotFollowALinkAtTheTemporaryName) {
  const fs::path d = fresh_dir("h5link");
  std::ofstream(d / "victim") << "keep me";
  fs::create_symlink(d / "victim", d / "out.h5.tmp");
  {
    h5::File f = h5::File::create((d / "out.h5").string());
    f.root().write_dataset("x", {1.0, 2.0, 3.0}, "nm");
    f.commit();
  }
  EXPECT_EQ(read(d / "victim"), "keep me");
  EXPECT_FALSE(fs::is_symlink(d / "out.h5"));
  EXPECT_EQ(h5::File::open_read_only((d / "out.h5").string()).root().read_dataset("x", "nm").size(), 3u);
  EXPECT_EQ(entries(d), (std::vector<std::string>{"out.h5", "out.h5.tmp", "victim"}));
}

TEST(AtomicWrite, FailedTextWriteSaysWhyAndLeavesThePreviousFile) {
  const fs::path d = fresh_dir("fail");
  io::write_atomically((d / "out.csv").string(), "previous\n");
  {
    FileSizeLimit limit(4096);
    try {
      io::write_atomically((d / "out.csv").string(), std::string(100000, 'x'));
      ADD_FAILURE() << "the write should have failed";
    } catch (const Error& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find((d / "out.csv").string()), std::string::npos) << m;
      EXPECT_NE(m.find("File too large"), std::string::npos) << m;
    }
  }
  EXPECT_EQ(read(d / "out.csv"), "previous\n");
  EXPECT_EQ(entries(d), std::vector<std::string>{"out.csv"}) << "no temporary left";
}

TEST(AtomicWrite, FailedHDF5WriteLeavesThePreviousFileAndNoTemporary) {
  const fs::path d = fresh_dir("h5fail");
  {
    h5::File f = h5::File::create((d / "out.h5").string());
    f.root().write_dataset("x", {1.0}, "nm");
    f.commit();
  }
  bool failed = false;
  {
    FileSizeLimit limit(64 * 1024);
    try {
      h5::File f = h5::File::create((d / "out.h5").string());
      std::vector<double> noise(200000);  // incompressible: the writer may compress datasets
      std::mt19937_64 rng(1);
      for (double& v : noise) v = static_cast<double>(rng()) * 0x1.0p-64;
      f.root().write_dataset("x", noise, "nm");
      f.commit();
    } catch (const std::exception& e) {
      failed = true;
      EXPECT_NE(std::string(e.what()).find("out.h5"), std::string::npos) << e.what();
    }
  }
  EXPECT_TRUE(failed);
  EXPECT_EQ(h5::File::open_read_only((d / "out.h5").string()).root().read_dataset("x", "nm").size(), 1u);
  EXPECT_EQ(entries(d), std::vector<std::string>{"out.h5"}) << "no temporary left";
}

TEST(AtomicWrite, MissingDirectoryIsReportedWithTheReason) {
  const fs::path d = fresh_dir("nodir");
  try {
    io::write_atomically((d / "no" / "out.csv").string(), "x");
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("No such file or directory"), std::string::npos) << e.what();
  }
}

// A result gets the permissions of any new file (0666 less the umask), not mkstemp's 0600: a
// table or curve on shared storage is readable by the group as the user's other files are.
TEST(AtomicWrite, ResultsGetTheUmaskPermissionsNotOwnerOnly) {
  const mode_t u = ::umask(0);
  ::umask(u);
  const fs::path d = fresh_dir("mode");
  io::write_atomically((d / "curve.csv").string(), "a,b\n1,2\n");
  const auto perms = fs::status(d / "curve.csv").permissions();
  EXPECT_EQ(static_cast<unsigned>(perms) & 0777u, 0666u & ~static_cast<unsigned>(u));
  if ((u & 044) == 0) {  // the usual umask 022
    EXPECT_NE(static_cast<unsigned>(perms & fs::perms::group_read), 0u);
  }
  fs::remove_all(d);
}

// SIGKILL cannot be caught: a writer killed in the middle of a file must leave nothing behind
// (the file is written unnamed, O_TMPFILE, and named only when complete). The pass criterion
// does not depend on when the signal lands: afterwards the directory holds nothing or the
// complete file.
TEST(AtomicWrite, WriterKilledMidFileLeavesNoTemporary) {
  const fs::path d = fresh_dir("killed");
  const std::size_t size = std::size_t{256} << 20;
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const std::string text(size, 'x');
    const char go = 1;
    if (::write(ready[1], &go, 1) != 1) ::_exit(2);
    io::write_atomically((d / "big.bin").string(), text);  // ~0.1-1 s for 256 MB
    ::_exit(0);
  }
  char go = 0;
  ASSERT_EQ(::read(ready[0], &go, 1), 1);  // the child is about to write
  ::usleep(20000);
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  const auto left = entries(d);
  if (!left.empty()) {  // (else killed before the file was named)
    ASSERT_EQ(left, std::vector<std::string>{"big.bin"});
    EXPECT_EQ(fs::file_size(d / "big.bin"), size);
  }
  ::close(ready[0]);
  ::close(ready[1]);
  fs::remove_all(d);
}

// A claimed output directory after a run that failed (the claim released without finish()):
// the directories the run made — the claimed one, its missing parents, snapshots/ inside —
// are gone if empty; one holding a file (a checkpoint) stays; a directory that existed before
// the run stays, and so does whatever else is in it; a finished run keeps everything.
TEST(OutputClaim, FailedRunLeavesNoEmptyDirectoryItMade) {
  const fs::path d = fresh_dir("claim");
  {
    io::OutputClaim claim((d / "a/b/run").string(), /*directory=*/true, io::Reuse::fresh);
    io::create_output_directory((d / "a/b/run/snapshots").string());
    EXPECT_TRUE(fs::is_directory(d / "a/b/run/snapshots"));
  }
  EXPECT_FALSE(fs::exists(d / "a")) << "the run's empty directories and the parents it made are left";
  EXPECT_TRUE(fs::is_directory(d));
  {
    io::OutputClaim claim((d / "kept/run").string(), /*directory=*/true, io::Reuse::fresh);
    io::create_output_directory((d / "kept/run/snapshots").string());
    io::write_atomically((d / "kept/run/checkpoint.h5").string(), "state");
  }
  EXPECT_TRUE(fs::exists(d / "kept/run/checkpoint.h5"));
  EXPECT_FALSE(fs::exists(d / "kept/run/snapshots"));
  fs::create_directories(d / "mine/empty_of_mine");
  {
    io::OutputClaim claim((d / "mine").string(), /*directory=*/true, io::Reuse::overwrite);
  }
  EXPECT_TRUE(fs::is_directory(d / "mine/empty_of_mine")) << "a directory the run did not make was removed";
  {
    io::OutputClaim claim((d / "done").string(), /*directory=*/true, io::Reuse::fresh);
    io::create_output_directory((d / "done/snapshots").string());
    claim.finish();
  }
  EXPECT_TRUE(fs::is_directory(d / "done/snapshots"));
  fs::remove_all(d);
}
