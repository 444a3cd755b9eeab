#include "madem/io/output_claim.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>
#include <sstream>

#include "madem/error.hpp"
#include "madem/io/atomic_file.hpp"

namespace madem::io {
namespace fs = std::filesystem;

namespace {

std::mutex& written_mutex() {
  static std::mutex m;
  return m;
}
std::vector<std::string>& written_list() {
  static std::vector<std::string> v;
  return v;
}
std::vector<std::string>& created_list() {  // directories this process made (under written_mutex)
  static std::vector<std::string> v;
  return v;
}

std::string lock_path_of(const std::string& path, bool directory) {
  return directory ? (fs::path(path) / lock_name).string() : path + ".lock";
}

// The pid recorded in a lock file (empty if unreadable).
std::string holder_of(const std::string& lock_path) {
  std::ifstream in(lock_path);
  std::string pid;
  in >> pid;
  return pid;
}

std::string held_message(const std::string& path, const std::string& lock_path) {
  const std::string pid = holder_of(lock_path);
  return path + ": another run is writing here (pid " + (pid.empty() ? "unknown" : pid) + ", lock " + lock_path +
         "); wait for it or choose another output";
}

// Is the lock at `lock_path` held by a live process? (Probe: take and release it at once.)
bool lock_is_held(const std::string& lock_path) {
  const int fd = ::open(lock_path.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return false;
  const bool held = ::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  ::close(fd);
  return held;
}

// Entries of a directory other than its lock and manifest, at most `limit` names.
std::vector<std::string> entries_of(const fs::path& dir, std::size_t limit, std::size_t* total) {
  std::vector<std::string> names;
  std::size_t n = 0;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name == lock_name || name == manifest_name) continue;
    if (names.size() < limit) names.push_back(name);
    ++n;
  }
  if (total) *total = n;
  return names;
}

std::string list_of(const std::vector<std::string>& names, std::size_t total) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  if (total > names.size()) s += ", … (" + std::to_string(total) + " entries)";
  return s;
}

// `path` if it exists, else its nearest existing ancestor (where it would be created).
fs::path nearest_existing(const fs::path& path) {
  std::error_code ec;
  fs::path p = fs::absolute(path, ec);
  while (!p.empty() && !fs::exists(fs::status(p, ec)) && p != p.parent_path()) p = p.parent_path();
  return p;
}

// Is `dir` (or the nearest existing ancestor, where it would be created) a writable directory?
std::string unusable_directory(const fs::path& dir) {
  std::error_code ec;
  const fs::path target = fs::absolute(dir, ec), p = nearest_existing(dir);
  const auto st = fs::status(p, ec);
  if (ec || !fs::exists(st)) return "no existing parent directory";
  if (!fs::is_directory(st)) return p == target ? "exists and is not a directory" : p.string() + " is not a directory";
  struct statvfs fs_info {};
  if (::statvfs(p.c_str(), &fs_info) == 0 && (fs_info.f_flag & ST_RDONLY)) return "is on a read-only file system";
  if (::access(p.c_str(), W_OK | X_OK) != 0)
    return (p == target ? std::string("is not writable") : p.string() + " is not writable") + " (" + errno_text(errno) +
           ")";
  return "";
}

}  // namespace

void record_written(const std::string& final_path) {
  std::lock_guard<std::mutex> g(written_mutex());
  written_list().push_back(fs::absolute(final_path).lexically_normal().string());
}

std::vector<std::string> create_output_directory(const std::string& dir) {
  const fs::path target = fs::absolute(dir).lexically_normal();
  std::vector<fs::path> missing;  // deepest first
  std::error_code ec;
  for (fs::path p = target; !p.empty() && !fs::exists(fs::symlink_status(p, ec)); p = p.parent_path()) {
    missing.push_back(p);
    if (p == p.parent_path()) break;
  }
  std::vector<std::string> made;
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    if (!fs::create_directory(*it, ec)) {
      if (ec) throw Error(it->string() + ": cannot create output directory: " + ec.message());
      continue;  // made meanwhile by someone else: not this run's
    }
    made.push_back(it->string());
    std::lock_guard<std::mutex> g(written_mutex());
    created_list().push_back(it->string());
  }
  if (!fs::is_directory(target, ec)) throw Error(target.string() + ": cannot create output directory: not a directory");
  return made;
}

unsigned long long writable_bytes(const std::string& path, Reuse reuse) {
  struct statvfs info {};
  if (::statvfs(nearest_existing(path).c_str(), &info) != 0)
    return std::numeric_limits<unsigned long long>::max();  // unknown: refuse nothing
  unsigned long long bytes = static_cast<unsigned long long>(info.f_bavail) * info.f_frsize;
  std::error_code ec;
  if (reuse != Reuse::fresh && fs::is_directory(fs::symlink_status(path, ec)))
    for (fs::recursive_directory_iterator it(path, ec), end; !ec && it != end; it.increment(ec)) {
      const std::uintmax_t size = it->is_regular_file(ec) ? it->file_size(ec) : 0;
      if (ec) return std::numeric_limits<unsigned long long>::max();  // unknown: refuse nothing
      bytes += size;
    }
  return bytes;
}

std::vector<std::string> written_files() {
  std::lock_guard<std::mutex> g(written_mutex());
  return written_list();
}

namespace {
// The problems of output_problems(); `ask_lock`: include "another run holds the lock" (the claim
// itself learns that by taking the lock).
std::vector<std::string> problems_of(const std::string& path, bool directory, Reuse reuse, bool ask_lock) {
  std::vector<std::string> p;
  std::error_code ec;
  const fs::path out(path);
  if (path.empty()) return {"the output path is empty"};
  const auto st = fs::symlink_status(out, ec);
  const bool exists = !ec && fs::exists(st);
  if (directory) {
    if (const std::string why = unusable_directory(out); !why.empty()) {
      p.push_back(path + ": output directory " + why);
      return p;
    }
    if (!exists) return p;  // (a restart's missing checkpoint is the protocol's to report)
    if (ask_lock && lock_is_held(lock_path_of(path, true))) p.push_back(held_message(path, lock_path_of(path, true)));
    std::size_t total = 0;
    const auto names = entries_of(out, 4, &total);
    if (reuse == Reuse::fresh && total > 0)
      p.push_back(path + ": output directory is not empty (" + list_of(names, total) +
                  "): it holds an earlier run's results; pass --overwrite to replace them, --restart to continue an "
                  "interrupted run, or choose another output");
    return p;
  }
  const fs::path parent = fs::absolute(out).parent_path();
  if (!fs::is_directory(parent, ec)) {
    p.push_back(path + ": output directory '" + parent.string() + "' does not exist");
    return p;
  }
  struct statvfs fs_info {};
  if (::statvfs(parent.c_str(), &fs_info) == 0 && (fs_info.f_flag & ST_RDONLY))
    p.push_back(path + ": output directory '" + parent.string() + "' is on a read-only file system");
  else if (::access(parent.c_str(), W_OK | X_OK) != 0) p.push_back(path + ": output directory '" + parent.string() + "' is not writable");
  if (exists && !fs::is_regular_file(st)) p.push_back(path + ": exists and is not a regular file");
  else if (exists && reuse == Reuse::fresh)
    p.push_back(path + ": exists (an earlier run's result); pass --overwrite to replace it, or choose another output");
  if (ask_lock && lock_is_held(lock_path_of(path, false))) p.push_back(held_message(path, lock_path_of(path, false)));
  return p;
}
}  // namespace

std::vector<std::string> output_problems(const std::string& path, bool directory, Reuse reuse) {
  return problems_of(path, directory, reuse, /*ask_lock=*/true);
}

OutputClaim::OutputClaim(const std::string& path, bool directory, Reuse reuse)
    : path_(path), lock_path_(lock_path_of(path, directory)), directory_(directory), restart_(reuse == Reuse::restart) {
  // everything but a held lock is known before anything is created
  if (const auto p = problems_of(path, directory, reuse, /*ask_lock=*/false); !p.empty()) throw Error(p.front());
  std::error_code ec;
  if (directory) made_ = create_output_directory(path);
  // lock: open (never following a link), flock, and make sure the file locked is still the one
  // at the lock's name (a holder that finished may have removed it meanwhile)
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(lock_path_.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd < 0) throw Error(lock_path_ + ": cannot create the output lock: " + errno_text(errno));
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int e = errno;
      ::close(fd);
      if (e == EWOULDBLOCK) throw Error(held_message(path, lock_path_));
      throw Error(lock_path_ + ": cannot lock: " + errno_text(e));
    }
    struct stat a {}, b {};
    if (::fstat(fd, &a) == 0 && ::lstat(lock_path_.c_str(), &b) == 0 && a.st_ino == b.st_ino && a.st_dev == b.st_dev) {
      fd_ = fd;
      break;
    }
    ::close(fd);
  }
  if (fd_ < 0) throw Error(lock_path_ + ": cannot take the output lock");
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) < 0) { /* the lock holds without the pid */ }

  // under the lock, the reuse rule again (another run may have finished meanwhile)
  if (const auto p = problems_of(path, directory, reuse, /*ask_lock=*/false); !p.empty()) {
    ::unlink(lock_path_.c_str());
    ::close(fd_);
    fd_ = -1;
    throw Error(p.front());
  }
  if (directory && reuse == Reuse::overwrite) {
    // remove what the previous run listed (files inside the directory only), keep the rest
    std::ifstream in(fs::path(path) / manifest_name);
    std::string rel;
    while (std::getline(in, rel)) {
      const fs::path r(rel);
      if (rel.empty() || r.is_absolute() || rel.find("..") != std::string::npos) continue;
      const fs::path f = fs::path(path) / r;
      bool through_link = false;  // a directory on the way replaced by a link: not ours to follow
      for (fs::path d = f.parent_path(); d != fs::path(path) && !d.empty() && d != d.parent_path(); d = d.parent_path())
        through_link = through_link || fs::is_symlink(fs::symlink_status(d, ec));
      if (through_link) continue;
      if (fs::is_regular_file(fs::symlink_status(f, ec)) || fs::is_symlink(fs::symlink_status(f, ec))) fs::remove(f, ec);
      for (fs::path d = f.parent_path(); d != fs::path(path) && fs::is_empty(d, ec); d = d.parent_path()) fs::remove(d, ec);
    }
    fs::remove(fs::path(path) / manifest_name, ec);
    std::size_t total = 0;
    const auto kept = entries_of(path, 4, &total);
    if (total > 0)
      std::fprintf(stderr, "%s: --overwrite keeps %zu entr%s no earlier madem run listed as its output (%s)\n", path.c_str(),
                   total, total == 1 ? "y" : "ies", list_of(kept, total).c_str());
  }
}

void OutputClaim::finish() {
  if (!directory_) {
    finished_ = true;
    return;
  }
  const fs::path root = fs::absolute(path_).lexically_normal();
  std::ostringstream m;
  std::string prefix = root.string();
  if (prefix.back() != '/') prefix += '/';
  std::error_code ec;
  std::vector<std::string> listed;
  if (restart_)  // the interrupted invocations wrote the rest: everything in the directory is this run's
    for (fs::recursive_directory_iterator it(root, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string name = it->path().filename().string();
      if (it->is_regular_file(ec) && name != lock_name && name != manifest_name) listed.push_back(it->path().string());
    }
  for (const std::string& f : written_files())
    if (f.compare(0, prefix.size(), prefix) == 0 && fs::exists(f, ec) &&
        std::find(listed.begin(), listed.end(), f) == listed.end())
      listed.push_back(f);
  for (const std::string& f : listed) m << f.substr(prefix.size()) << '\n';
  write_atomically((root / manifest_name).string(), m.str());
  finished_ = true;
}

OutputClaim::~OutputClaim() {
  if (fd_ < 0) return;
  ::unlink(lock_path_.c_str());  // while held: a run waiting to lock re-checks the name (above)
  ::close(fd_);
  if (finished_ || !directory_) return;
  // a failed run: the directories it made in the claimed one, that one and its parents the claim
  // made, deepest first, each if still empty; a real directory only (a link planted at the name
  // is neither followed nor removed)
  const std::string root = fs::absolute(path_).lexically_normal().string();
  std::vector<std::string> made = made_;
  {
    std::lock_guard<std::mutex> g(written_mutex());
    for (const std::string& d : created_list())
      if (d == root || (d.size() > root.size() && d.compare(0, root.size(), root) == 0 && d[root.size()] == '/'))
        made.push_back(d);
  }
  std::sort(made.begin(), made.end(), [](const std::string& a, const std::string& b) { return a.size() > b.size(); });
  std::error_code ec;
  for (const std::string& d : made)
    if (fs::is_directory(fs::symlink_status(d, ec)) && fs::is_empty(d, ec) && !ec) fs::remove(d, ec);
}

}  // namespace madem::io
