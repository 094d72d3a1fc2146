#include "cubemono/core/folder_write.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <set>

namespace cubemono {
namespace {

namespace fs = std::filesystem;

std::string in_quotes(const fs::path& p) { return "'" + p.string() + "'"; }

[[noreturn]] void fail(const std::string& what, int error) {
  throw WriteError("cannot " + what + ": " + std::strerror(error) + "; nothing was changed");
}

// Called just before each step that changes the disk. $CUBEMONO_FAULT_STEP names the step of
// this process's writes (counted from 1) at which to stop: a kill models a crash at that instant; a
// failure (":fail"), a full disk or an I/O error there, only where the write can still be undone.
// The variable is read at every step, so that a test may set it in a forked child.
// $CUBEMONO_FAULT_DELAY_MS slows every step down (the tests of concurrent writers: they overlap).
void fault_point(const std::string& what, bool can_fail) {
  static long count = 0;
  if (const char* delay = std::getenv("CUBEMONO_FAULT_DELAY_MS")) ::usleep(static_cast<useconds_t>(std::atol(delay)) * 1000);
  const char* plan = std::getenv("CUBEMONO_FAULT_STEP");
  if (plan == nullptr) return;
  char* end = nullptr;
  const long step = std::strtol(plan, &end, 10);
  if (step <= 0 || ++count != step) return;
  if (std::strcmp(end, ":fail") != 0) ::kill(::getpid(), SIGKILL);
  if (can_fail) throw WriteError("cannot " + what + ": injected failure ($CUBEMONO_FAULT_STEP); nothing was changed");
}

void sync_folder(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

void write_file_synced(const fs::path& path, const std::string& content) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) fail("write " + in_quotes(path), errno);
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int e = n < 0 ? errno : EIO;
      ::close(fd);
      ::unlink(path.c_str());
      fail("write " + in_quotes(path), e);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const int e = errno;
    ::unlink(path.c_str());
    fail("write " + in_quotes(path), e);
  }
}

// The output folder as an absolute path without symbolic links or a trailing '/', refused if the
// exchange would be wrong for it.
fs::path output_path(const std::string& dir) {
  if (dir.empty()) throw WriteError("the output folder's name is empty");
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::absolute(dir), ec);
  if (ec) throw WriteError("cannot write into " + in_quotes(dir) + ": " + ec.message());
  if (!p.has_filename()) p = p.parent_path();
  if (p == p.root_path() || !p.has_filename()) throw WriteError("cannot write into " + in_quotes(dir) + ": it is the root folder");
  const fs::path cwd = fs::current_path(ec);
  if (!ec) {
    const fs::path inside = cwd.lexically_relative(p);
    if (!inside.empty() && *inside.begin() != "..")
      throw WriteError("cannot write into " + in_quotes(dir) +
                       ": it is or holds the current directory, and an output folder is replaced as a whole (give a folder of its own)");
  }
  return p;
}

// Makes the missing folders down to `dir`; returns those made, outermost first.
std::vector<fs::path> make_folders(const fs::path& dir) {
  std::vector<fs::path> missing, made;
  std::error_code ec;
  for (fs::path q = dir; !q.empty() && !fs::exists(fs::symlink_status(q, ec)); q = q.parent_path()) {
    missing.push_back(q);
    if (q == q.root_path()) break;
  }
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    if (::mkdir(it->c_str(), 0777) != 0 && errno != EEXIST) {
      const int e = errno;
      for (auto m = made.rbegin(); m != made.rend(); ++m) ::rmdir(m->c_str());
      fail("create the folder " + in_quotes(*it), e);
    }
    made.push_back(*it);
  }
  if (!fs::is_directory(dir, ec)) {
    for (auto m = made.rbegin(); m != made.rend(); ++m) ::rmdir(m->c_str());
    throw WriteError("cannot write into " + in_quotes(dir) + ": it is not a folder");
  }
  return made;
}

// An exclusive flock on a folder, held until destruction, on the inode that the folder's name
// still names once the lock is held (a writer before us may have replaced the folder).
class FolderLock {
 public:
  FolderLock(const fs::path& dir, const WriteProgress& progress) {
    for (;;) {
      fd_ = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
      if (fd_ < 0) fail("open the folder " + in_quotes(dir), errno);
      if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
        if (errno != EWOULDBLOCK) release_and_fail("lock the folder " + in_quotes(dir));
        if (progress) progress("waiting for another cubemono process that writes into " + in_quotes(dir));
        while (::flock(fd_, LOCK_EX) != 0)
          if (errno != EINTR) release_and_fail("lock the folder " + in_quotes(dir));
      }
      struct stat held {}, now {};
      if (::fstat(fd_, &held) == 0 && ::stat(dir.c_str(), &now) == 0 && held.st_dev == now.st_dev && held.st_ino == now.st_ino)
        return;
      ::close(fd_);
    }
  }
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  ~FolderLock() { ::close(fd_); }  // closing the descriptor releases the lock
  void sync() const { ::fsync(fd_); }

 private:
  [[noreturn]] void release_and_fail(const std::string& what) {
    const int e = errno;
    ::close(fd_);
    fail(what, e);
  }
  int fd_ = -1;
};

std::string leftover_prefix(const std::string& name) { return "." + name + ".cubemono-"; }

// What writers that died left beside `target` (the lock is held, so none of them is alive): the
// old content moved aside by the two-rename fallback goes back if the new never arrived; every
// other leftover is removed.
void remove_leftovers(const fs::path& parent, const std::string& name, const fs::path& target) {
  std::error_code ec;
  const fs::path aside = parent / (leftover_prefix(name) + "aside");
  if (!fs::exists(fs::symlink_status(target, ec)) && fs::is_directory(fs::symlink_status(aside, ec)))
    if (::rename(aside.c_str(), target.c_str()) != 0) fail("restore " + in_quotes(target) + " from " + in_quotes(aside), errno);
  std::vector<fs::path> found;
  const std::string prefix = leftover_prefix(name);
  for (auto it = fs::directory_iterator(parent, ec); !ec && it != fs::directory_iterator(); it.increment(ec))
    if (it->path().filename().string().compare(0, prefix.size(), prefix) == 0) found.push_back(it->path());
  for (const fs::path& p : found) fs::remove_all(p, ec);
}

// The names a write gives files, and the folders above them, relative to the output folder.
struct Layout {
  std::set<fs::path> files, folders;
};

Layout layout_of(const FileContents& files) {
  Layout l;
  for (const auto& f : files) {
    const fs::path name = fs::path(f.first).lexically_normal();
    if (f.first.empty() || name.is_absolute() || name.empty() || *name.begin() == ".." || !name.has_filename())
      throw std::logic_error("write_into_folder: bad file name '" + f.first + "'");
    if (!l.files.insert(name).second) throw std::logic_error("write_into_folder: '" + f.first + "' named twice");
    for (fs::path up = name.parent_path(); !up.empty(); up = up.parent_path()) l.folders.insert(up);
  }
  return l;
}

// One entry of the old content, whole, into the new: regular files as hard links (a copy where
// the file system refuses the link), folders made anew, symbolic links as they are.
void carry_entry(const fs::path& from, const fs::path& to) {
  fault_point("carry " + in_quotes(from) + " over", true);
  struct stat st {};
  if (::lstat(from.c_str(), &st) != 0) fail("read " + in_quotes(from), errno);
  if (S_ISLNK(st.st_mode)) {
    std::error_code ec;
    fs::copy_symlink(from, to, ec);
    if (ec) fail("copy the link " + in_quotes(from), ec.value());
  } else if (S_ISDIR(st.st_mode)) {
    if (::mkdir(to.c_str(), st.st_mode & 07777) != 0) fail("create the folder " + in_quotes(to), errno);
    std::vector<fs::path> children;
    std::error_code ec;
    for (auto it = fs::directory_iterator(from, ec); !ec && it != fs::directory_iterator(); it.increment(ec))
      children.push_back(it->path().filename());
    if (ec) fail("read the folder " + in_quotes(from), ec.value());
    for (const fs::path& c : children) carry_entry(from / c, to / c);
  } else if (S_ISREG(st.st_mode)) {
    if (::link(from.c_str(), to.c_str()) != 0) {
      std::error_code ec;
      fs::copy_file(from, to, ec);
      if (ec) fail("carry " + in_quotes(from) + " over", ec.value());
    }
  } else {
    throw WriteError("cannot keep " + in_quotes(from) +
                     " in the folder's new content: it is a device, socket or pipe (move it elsewhere); nothing was changed");
  }
}

// Every entry of the old folder that the new content does not replace, into the new folder.
void carry_old(const fs::path& old_dir, const fs::path& new_dir, const fs::path& rel, const Layout& layout) {
  std::vector<fs::path> names;
  std::error_code ec;
  for (auto it = fs::directory_iterator(old_dir / rel, ec); !ec && it != fs::directory_iterator(); it.increment(ec))
    names.push_back(it->path().filename());
  if (ec) fail("read the folder " + in_quotes(old_dir / rel), ec.value());
  std::sort(names.begin(), names.end());
  for (const fs::path& n : names) {
    const fs::path r = rel / n;
    const bool folder = fs::is_directory(fs::symlink_status(old_dir / r, ec));
    if (layout.files.count(r) != 0) {
      if (folder) throw WriteError("cannot write " + in_quotes(old_dir / r) + ": a folder of that name is in the way; nothing was changed");
      continue;
    }
    if (layout.folders.count(r) != 0) {
      if (!folder) throw WriteError("cannot write into " + in_quotes(old_dir / r) + ": a file of that name is in the way; nothing was changed");
      carry_old(old_dir, new_dir, r, layout);
      continue;
    }
    carry_entry(old_dir / r, new_dir / r);
  }
}

// Puts the staging folder's content under the target's name; afterwards the staging name holds
// the old content. Without RENAME_EXCHANGE (a file system that lacks it), two renames, with the
// old content under the "aside" name in between (remove_leftovers puts it back after a crash).
void exchange(const fs::path& staging, const fs::path& target, const fs::path& parent, const std::string& name) {
  const bool forbidden = std::getenv("CUBEMONO_NO_EXCHANGE") != nullptr;  // the tests' way to the fallback
  if (!forbidden && ::renameat2(AT_FDCWD, staging.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) == 0) return;
  if (!forbidden && errno != EINVAL && errno != ENOSYS && errno != ENOTSUP) fail("switch " + in_quotes(target) + " to its new content", errno);
  const fs::path aside = parent / (leftover_prefix(name) + "aside");
  if (::rename(target.c_str(), aside.c_str()) != 0) fail("move " + in_quotes(target) + " aside", errno);
  fault_point("move the new content of " + in_quotes(target) + " in", false);
  if (::rename(staging.c_str(), target.c_str()) != 0) {
    const int e = errno;
    ::rename(aside.c_str(), target.c_str());
    fail("move the new content of " + in_quotes(target) + " in", e);
  }
  ::rename(aside.c_str(), staging.c_str());
}

// The whole write: lock, leftovers, staging, the switch, the old content's removal.
void publish(const std::string& dir, const std::function<void(const fs::path&)>& build, const Layout* keep_others,
             const WriteProgress& progress) {
  const fs::path target = output_path(dir);
  const fs::path parent = target.parent_path();
  const std::string name = target.filename().string();
  const std::vector<fs::path> made = make_folders(parent);
  try {
    FolderLock lock(parent, progress);
    remove_leftovers(parent, name, target);
    struct stat old {};
    const bool has_old = ::lstat(target.c_str(), &old) == 0;
    if (has_old && !S_ISDIR(old.st_mode)) throw WriteError("cannot write into " + in_quotes(dir) + ": it is a file, not a folder");
    const fs::path staging = parent / (leftover_prefix(name) + std::to_string(::getpid()));
    if (::mkdir(staging.c_str(), 0777) != 0) fail("create the staging folder " + in_quotes(staging), errno);
    try {
      try {
        build(staging);
      } catch (const WriteError& e) {
        // Name the file where the user will look for it, not in the staging folder.
        std::string what = e.what();
        const std::string from = staging.string(), to = target.string();
        for (std::size_t at = what.find(from); at != std::string::npos; at = what.find(from, at + to.size()))
          what.replace(at, from.size(), to);
        throw WriteError(what);
      }
      if (has_old && keep_others != nullptr) carry_old(target, staging, {}, *keep_others);
      if (has_old) ::chmod(staging.c_str(), old.st_mode & 07777);
      sync_folder(staging);
      fault_point("switch " + in_quotes(target) + " to its new content", true);
      if (has_old) {
        exchange(staging, target, parent, name);
      } else if (::rename(staging.c_str(), target.c_str()) != 0) {
        fail("move the new folder " + in_quotes(target) + " in", errno);
      }
    } catch (...) {
      std::error_code ec;
      fs::remove_all(staging, ec);
      throw;
    }
    lock.sync();
    fault_point("remove the old content of " + in_quotes(target), false);
    std::error_code ec;
    if (has_old) fs::remove_all(staging, ec);
    fault_point("finish writing " + in_quotes(target), false);
  } catch (...) {
    for (auto m = made.rbegin(); m != made.rend(); ++m) ::rmdir(m->c_str());
    throw;
  }
}

}  // namespace

void write_new_files(const std::string& folder, const FileContents& files) {
  const Layout layout = layout_of(files);
  for (const fs::path& f : layout.folders) {
    const fs::path p = fs::path(folder) / f;
    if (::mkdir(p.c_str(), 0777) != 0 && errno != EEXIST) fail("create the folder " + in_quotes(p), errno);
  }
  for (const auto& [name, content] : files) {
    const fs::path p = fs::path(folder) / fs::path(name).lexically_normal();
    fault_point("write " + in_quotes(p), true);
    write_file_synced(p, content);
  }
  for (const fs::path& f : layout.folders) sync_folder(fs::path(folder) / f);
}

void write_into_folder(const std::string& dir, const FileContents& files, const WriteProgress& progress) {
  const Layout layout = layout_of(files);
  publish(dir, [&](const fs::path& staging) { write_new_files(staging.string(), files); }, &layout, progress);
}

void replace_folder(const std::string& dir, const std::function<void(const std::string&)>& fill, const WriteProgress& progress) {
  publish(dir, [&](const fs::path& staging) { fill(staging.string()); }, nullptr, progress);
}

}  // namespace cubemono
