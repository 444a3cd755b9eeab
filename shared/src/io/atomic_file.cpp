#include "madem/io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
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

void write_atomically(const std::string& final_path, const std::string& text) {
  const bool fault = inject_write_fault(final_path);
  const Temporary t = create_temporary_beside(final_path);
  auto fail = [&](const char* what, int e) {
    ::close(t.fd);
    ::unlink(t.path.c_str());
    throw Error(final_path + ": " + what + ": " + errno_text(e));
  };
  const char* p = text.data();
  std::size_t left = fault ? text.size() / 2 : text.size();
  while (left > 0) {
    const ssize_t n = ::write(t.fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("write failed", errno);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (fault) fail("write failed", ENOSPC);
  if (::fsync(t.fd) != 0 && errno != EINVAL) fail("write failed", errno);
  if (::close(t.fd) != 0) {
    const int e = errno;
    ::unlink(t.path.c_str());
    throw Error(final_path + ": write failed: " + errno_text(e));
  }
  move_into_place(t.path, final_path);
  record_written(final_path);
}

}  // namespace madem::io
