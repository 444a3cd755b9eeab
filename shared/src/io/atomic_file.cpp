#include "madem/io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <random>
#include <type_traits>
#include <vector>

#include "madem/error.hpp"
#include "madem/io/output_claim.hpp"

namespace madem::io {

std::string errno_text(int e) {
  char buf[256];
  // GNU strerror_r returns the message (maybe not in buf); XSI returns 0 and fills buf
  const auto r = strerror_r(e, buf, sizeof buf);
  if constexpr (std::is_same_v<decltype(r), int>) return r == 0 ? std::string(buf) : "error " + std::to_string(e);
  else return std::string(r);
}

namespace {
// The process's umask, read once (umask() can only be read by setting it: done before any
// thread writes, on the first output).
mode_t process_umask() {
  static const mode_t m = [] {
    const mode_t u = ::umask(022);
    ::umask(u);
    return u;
  }();
  return m;
}
}  // namespace

Temporary create_temporary_beside(const std::string& final_path) {
  std::string name = final_path + ".tmp.XXXXXX";
  std::vector<char> templ(name.begin(), name.end());
  templ.push_back('\0');
  const int fd = ::mkstemp(templ.data());
  if (fd < 0) {
    const int e = errno;
    throw Error(final_path + ": cannot create the output file: " + errno_text(e));
  }
  // mkstemp creates 0600; a result gets the permissions any new file gets here (0666 less the
  // umask), so that results on shared storage are readable as the user's other files are
  if (::fchmod(fd, 0666 & ~process_umask()) != 0) {
    const int e = errno;
    ::close(fd);
    ::unlink(templ.data());
    throw Error(final_path + ": cannot set the output file's permissions: " + errno_text(e));
  }
  return {std::string(templ.data()), fd};
}

void move_into_place(const std::string& from, const std::string& to) {
  if (std::rename(from.c_str(), to.c_str()) != 0) {
    const int e = errno;
    ::unlink(from.c_str());
    throw Error(to + ": cannot move the finished file into place: " + errno_text(e));
  }
}

namespace {
// Test-only fault point of the one write path: MADEM_FAULT_WRITE=[SUBSTRING:]N makes the N-th
// atomic write (of a file whose name, without its directory, contains SUBSTRING) fail as a full disk would, after half its
// bytes — the fault suite (tests/reliability) injects failures into every program this way.
bool inject_write_fault(const std::string& final_path) {
  static const char* spec = std::getenv("MADEM_FAULT_WRITE");
  if (!spec || !*spec) return false;
  static std::mutex m;
  static long seen = 0;
  const std::string s(spec);
  const auto colon = s.rfind(':');
  const std::string pattern = colon == std::string::npos ? "" : s.substr(0, colon);
  const long n = std::atol(s.c_str() + (colon == std::string::npos ? 0 : colon + 1));
  const std::string name = final_path.substr(final_path.find_last_of('/') + 1);  // npos + 1 = 0
  if (name.find(pattern) == std::string::npos) return false;
  std::lock_guard<std::mutex> g(m);
  return ++seen == n;
}
}  // namespace

namespace {
// An unnamed file in the directory of `final_path` (O_TMPFILE): a run killed while writing —
// SIGKILL cannot be caught — leaves nothing behind. fd < 0 where the file system has no
// O_TMPFILE (then the named temporary of create_temporary_beside is used).
int unnamed_file_beside(const std::string& final_path) {
#ifdef O_TMPFILE
  static const bool proc_fd = ::access("/proc/self/fd", X_OK) == 0;  // how the file is named later
  if (!proc_fd) return -1;
  const auto slash = final_path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : (slash == 0 ? "/" : final_path.substr(0, slash));
  return ::open(dir.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);  // mode less the umask
#else
  (void)final_path;
  return -1;
#endif
}

// Gives the unnamed file `fd` the name `final_path`: linked there directly when the name is free
// (no temporary name ever exists), else linked at a fresh unpredictable name beside it (linkat
// never follows or replaces what is there) and renamed over the old file. Returns errno or 0.
int name_unnamed_file(int fd, const std::string& final_path) {
  const std::string proc = "/proc/self/fd/" + std::to_string(fd);
  if (::linkat(AT_FDCWD, proc.c_str(), AT_FDCWD, final_path.c_str(), AT_SYMLINK_FOLLOW) == 0) return 0;
  if (errno != EEXIST) return errno;
  static const char digits[] = "abcdefghijklmnopqrstuvwxyz0123456789";
  std::random_device rd;
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::string name = final_path + ".tmp.";
    for (int k = 0; k < 8; ++k) name += digits[rd() % (sizeof digits - 1)];
    if (::linkat(AT_FDCWD, proc.c_str(), AT_FDCWD, name.c_str(), AT_SYMLINK_FOLLOW) != 0) {
      if (errno == EEXIST) continue;
      return errno;
    }
    if (std::rename(name.c_str(), final_path.c_str()) != 0) {
      const int e = errno;
      ::unlink(name.c_str());
      return e;
    }
    return 0;
  }
  return EEXIST;
}

// Writes all of `text` (half of it when `fault`, then ENOSPC) and syncs. Returns errno or 0.
int write_all(int fd, const std::string& text, bool fault) {
  const char* p = text.data();
  std::size_t left = fault ? text.size() / 2 : text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (fault) return ENOSPC;
  if (::fsync(fd) != 0 && errno != EINVAL) return errno;
  return 0;
}
}  // namespace

void write_atomically(const std::string& final_path, const std::string& text) {
  const bool fault = inject_write_fault(final_path);
  if (const int fd = unnamed_file_beside(final_path); fd >= 0) {
    if (const int e = write_all(fd, text, fault)) {
      ::close(fd);  // the unnamed file goes with its descriptor
      throw Error(final_path + ": write failed: " + errno_text(e));
    }
    const int e = name_unnamed_file(fd, final_path);
    ::close(fd);
    if (e != 0) throw Error(final_path + ": cannot move the finished file into place: " + errno_text(e));
    record_written(final_path);
    return;
  }
  // no O_TMPFILE here: a named temporary, renamed into place (a SIGKILL may leave it)
  const Temporary t = create_temporary_beside(final_path);
  if (const int e = write_all(t.fd, text, fault)) {
    ::close(t.fd);
    ::unlink(t.path.c_str());
    throw Error(final_path + ": write failed: " + errno_text(e));
  }
  if (::close(t.fd) != 0) {
    const int e = errno;
    ::unlink(t.path.c_str());
    throw Error(final_path + ": write failed: " + errno_text(e));
  }
  move_into_place(t.path, final_path);
  record_written(final_path);
}

}  // namespace madem::io
