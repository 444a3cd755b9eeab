#include "madem/io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <type_traits>
#include <vector>

#include "madem/error.hpp"

namespace madem::io {

std::string errno_text(int e) {
  char buf[256];
  // GNU strerror_r returns the message (maybe not in buf); XSI returns 0 and fills buf
  const auto r = strerror_r(e, buf, sizeof buf);
  if constexpr (std::is_same_v<decltype(r), int>) return r == 0 ? std::string(buf) : "error " + std::to_string(e);
  else return std::string(r);
}

Temporary create_temporary_beside(const std::string& final_path) {
  std::string name = final_path + ".tmp.XXXXXX";
  std::vector<char> templ(name.begin(), name.end());
  templ.push_back('\0');
  const int fd = ::mkstemp(templ.data());
  if (fd < 0) {
    const int e = errno;
    throw Error(final_path + ": cannot create the output file: " + errno_text(e));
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

void write_atomically(const std::string& final_path, const std::string& text) {
  const Temporary t = create_temporary_beside(final_path);
  auto fail = [&](const char* what, int e) {
    ::close(t.fd);
    ::unlink(t.path.c_str());
    throw Error(final_path + ": " + what + ": " + errno_text(e));
  };
  const char* p = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(t.fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("write failed", errno);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(t.fd) != 0 && errno != EINVAL) fail("write failed", errno);
  if (::close(t.fd) != 0) {
    const int e = errno;
    ::unlink(t.path.c_str());
    throw Error(final_path + ": write failed: " + errno_text(e));
  }
  move_into_place(t.path, final_path);
}

}  // namespace madem::io
