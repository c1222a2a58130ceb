#include "platform/output_path.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

namespace vsss {

namespace {

std::runtime_error refusal(const OutputTarget& t, const std::string& why) {
  return std::runtime_error(t.option + " " + t.path + ": " + why);
}

// "a.vsslog-wal " when `p` is not the path the user gave, so that the message says which file.
std::string which(const OutputTarget& t, const std::string& p) {
  return p == t.path ? std::string() : p + " ";
}

std::string kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISLNK(mode)) return "a symbolic link";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device node";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISREG(mode)) return "a file";
  return "not a regular file";
}

// Whether something is at `p` (without following a symbolic link); throws when it may not be
// replaced, or may be only with force and force is off (saying `what_it_is` of it then).
bool check_one(const OutputTarget& t, const std::string& p, const std::string& what_it_is = {}) {
  struct stat st {};
  if (::lstat(p.c_str(), &st) != 0) {
    if (errno == ENOENT) return false;
    throw refusal(t, "cannot check " + which(t, p) + "(" + std::strerror(errno) + ")");
  }
  if (!S_ISREG(st.st_mode))
    throw refusal(t, which(t, p) + "is " + kind_of(st.st_mode) +
                         "; only a regular file is ever replaced, even with --force");
  if (!t.force)
    throw refusal(t, (p == t.path ? std::string("exists") : p + " exists") + what_it_is +
                         "; use --force to replace it");
  return true;
}

void require_path(const OutputTarget& t) {
  if (t.path.empty()) throw std::runtime_error(t.option + ": the path is empty");
}

void check_with_companions(const OutputTarget& t, const std::string& p,
                           const std::string& what_it_is = {}) {
  require_path(t);
  check_one(t, p, what_it_is);
  for (const std::string& suffix : t.companions) check_one(t, p + suffix, what_it_is);
}

// Removes the regular file at `p`, checked by check_one just before.
void remove_replaced(const OutputTarget& t, const std::string& p) {
  struct stat st {};
  if (::lstat(p.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return;
  if (::unlink(p.c_str()) != 0 && errno != ENOENT)
    throw refusal(t, "cannot remove " + p + " to replace it (" + std::strerror(errno) + ")");
}

void claim(const OutputTarget& t, const std::string& p, const std::string& what_it_is = {}) {
  check_with_companions(t, p, what_it_is);
  if (t.force) {
    // The companions first: a file never sits beside a journal that is not its own.
    for (const std::string& suffix : t.companions) remove_replaced(t, p + suffix);
    remove_replaced(t, p);
  }
  const int fd = ::open(p.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
  if (fd < 0) {
    if (errno == EEXIST) throw refusal(t, which(t, p) + "appeared meanwhile; it was left alone");
    throw refusal(t, "cannot create " + which(t, p) + "(" + std::strerror(errno) + ")");
  }
  ::close(fd);
}

// rename(2) that fails rather than replace: renameat2 with RENAME_NOREPLACE, else a hard link,
// else (a file system with neither, FAT) a rename right after checking that the name is free.
// Returns 0 or an errno.
int rename_no_replace(const std::string& from, const std::string& to) {
  if (::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_NOREPLACE) == 0) return 0;
  if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP) return errno;
  if (::link(from.c_str(), to.c_str()) == 0) {
    ::unlink(from.c_str());
    return 0;
  }
  if (errno != EPERM && errno != ENOTSUP && errno != EOPNOTSUPP) return errno;
  struct stat st {};
  if (::lstat(to.c_str(), &st) == 0) return EEXIST;
  return ::rename(from.c_str(), to.c_str()) == 0 ? 0 : errno;
}

bool directory_is_empty(const OutputTarget& t) {
  DIR* d = ::opendir(t.path.c_str());
  if (!d) throw refusal(t, std::string("cannot read the directory (") + std::strerror(errno) + ")");
  bool empty = true;
  while (const dirent* e = ::readdir(d)) {
    const std::string name = e->d_name;
    if (name != "." && name != "..") {
      empty = false;
      break;
    }
  }
  ::closedir(d);
  return empty;
}

}  // namespace

void check_output_file(const OutputTarget& t) {
  check_with_companions(t, t.path);
}

void claim_output_file(const OutputTarget& t) {
  claim(t, t.path);
}

std::string partial_path(const std::string& path, PartialName name) {
  const std::size_t slash = path.rfind('/');
  const std::size_t dot = path.rfind('.');
  // An extension is a dot in the file name after its first character (".bashrc" has none).
  const bool has_extension =
      dot != std::string::npos && dot > (slash == std::string::npos ? 0 : slash + 1);
  if (name == PartialName::Suffix || !has_extension) return path + ".partial";
  return path.substr(0, dot) + ".partial" + path.substr(dot);
}

std::string claim_partial_file(const OutputTarget& t, PartialName name) {
  // An empty t.path is refused by claim's check before anything is created.
  const std::string p = partial_path(t.path, name);
  claim(t, p, " (the output of a run that did not finish: look at it before replacing it)");
  return p;
}

void publish_output_file(const std::string& written, const OutputTarget& t) {
  const std::string kept = "; the new output is kept as " + written;
  try {
    check_with_companions(t, t.path);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(e.what() + kept);
  }
  int error = 0;
  if (t.force) {
    for (const std::string& suffix : t.companions) remove_replaced(t, t.path + suffix);
    // rename(2) replaces a regular file atomically and refuses to replace a directory.
    if (::rename(written.c_str(), t.path.c_str()) != 0) error = errno;
  } else {
    error = rename_no_replace(written, t.path);
  }
  if (error == EEXIST) throw refusal(t, "appeared while the output was written" + kept);
  if (error != 0)
    throw refusal(t, std::string("cannot rename onto it (") + std::strerror(error) + ")" + kept);
}

void discard_output_file(const std::string& path,
                         const std::vector<std::string>& companions) noexcept {
  const auto remove_regular = [](const std::string& p) {
    struct stat st {};
    if (::lstat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode)) ::unlink(p.c_str());
  };
  for (const std::string& suffix : companions) remove_regular(path + suffix);
  remove_regular(path);
}

void check_output_directory(const OutputTarget& t) {
  require_path(t);
  struct stat st {};
  if (::stat(t.path.c_str(), &st) != 0) {
    // A dangling symbolic link is not nothing: creating the directory would fail on it anyway.
    struct stat link {};
    if (errno == ENOENT && ::lstat(t.path.c_str(), &link) != 0) return;
    throw refusal(t, std::string("cannot check it (") + std::strerror(errno) + ")");
  }
  if (!S_ISDIR(st.st_mode))
    throw refusal(t, "is " + kind_of(st.st_mode) +
                         ", not a directory; it is never replaced, even with --force");
  if (!t.force && !directory_is_empty(t))
    throw refusal(t,
                  "is a directory with entries in it; use --force to write into it anyway "
                  "(only the files written are replaced)");
}

}  // namespace vsss
