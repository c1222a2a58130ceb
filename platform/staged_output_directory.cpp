#include "platform/staged_output_directory.h"

#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <utility>

namespace vsss {

namespace fs = std::filesystem;

StagedOutputDirectory::StagedOutputDirectory(OutputTarget target) : target_(std::move(target)) {
  check_output_directory(target_);
  const auto fail = [&](const std::string& what) {
    return std::runtime_error(target_.option + " " + target_.path + ": " + what + " (" +
                              std::strerror(errno) + ")");
  };
  struct stat st {};
  if (::stat(target_.path.c_str(), &st) != 0) {
    std::error_code ec;
    fs::create_directories(target_.path, ec);
    if (ec) {
      errno = ec.value();
      throw fail("cannot create the directory");
    }
    created_dir_ = true;
  }
  // Inside DIR, so that the files move in by rename(2), never by copying across file systems.
  std::string tmpl = (fs::path(target_.path) / "partial-XXXXXX").string();
  if (!::mkdtemp(tmpl.data())) {
    const int error = errno;
    if (created_dir_) ::rmdir(target_.path.c_str());
    errno = error;
    throw fail("cannot create a staging directory in it");
  }
  staging_ = tmpl;
  on_signal_ = std::make_unique<TerminationCleanup>([this] {
    if (!abandon()) return;  // published already: the output is whole
    const std::string note = "vsss: interrupted; nothing was written into " + target_.path + "\n";
    [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, note.data(), note.size());
  });
}

StagedOutputDirectory::~StagedOutputDirectory() {
  on_signal_.reset();  // first: the signal's thread must not clean up beside this
  if (!done_) clean_up();
}

std::vector<std::string> StagedOutputDirectory::staged_names() const {
  std::vector<std::string> names;
  for (const fs::directory_entry& e : fs::directory_iterator(staging_)) {
    if (!e.is_regular_file() || e.is_symlink())
      throw std::runtime_error(target_.option + " " + target_.path + ": " + e.path().string() +
                               " is not a regular file; the staging directory is kept");
    names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<std::string> StagedOutputDirectory::publish() {
  // Moved in whole or not at all: a signal meanwhile is acted on once this returns.
  return on_signal_->hold([this] { return publish_now(); });
}

namespace {

// The names an earlier run listed in DIR's manifest that are plain file names (no path, nothing
// hidden): only those may be removed, and only when regular files.
std::vector<std::string> previous_outputs(const std::string& manifest) {
  std::vector<std::string> names;
  struct stat st {};
  if (::lstat(manifest.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return names;
  std::ifstream in(manifest);
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line.front() != '.' && line.find('/') == std::string::npos &&
        line.find('\0') == std::string::npos)
      names.push_back(line);
  return names;
}

}  // namespace

std::vector<std::string> StagedOutputDirectory::publish_now() {
  if (done_) throw std::logic_error(target_.path + ": output already published");
  done_ = true;
  const std::vector<std::string> names = staged_names();
  const std::string manifest = (fs::path(target_.path) / kManifestName).string();
  const std::vector<std::string> before = previous_outputs(manifest);
  {
    std::ofstream list((fs::path(staging_) / kManifestName).string());
    for (const std::string& name : names) list << name << '\n';
    if (!list.flush()) {
      clean_up();
      throw std::runtime_error(target_.option + " " + target_.path +
                               ": cannot write the list of its files; nothing was written into it");
    }
  }
  const auto target_of = [&](const std::string& name) {
    return OutputTarget{target_.option, (fs::path(target_.path) / name).string(), target_.force,
                        target_.companions};
  };
  std::vector<std::string> moved = names;
  moved.push_back(kManifestName);  // checked with the others, moved in last
  for (const std::string& name : moved) {
    try {
      check_output_file(target_of(name));
    } catch (const std::runtime_error& e) {
      // Nothing was moved yet: DIR stays as it was, and the files just written go.
      clean_up();
      throw std::runtime_error(std::string(e.what()) + "; nothing was written into " +
                               target_.path);
    }
  }
  for (const std::string& name : moved)
    publish_output_file((fs::path(staging_) / name).string(), target_of(name));
  for (const std::string& old : before)
    if (!std::binary_search(names.begin(), names.end(), old))
      discard_output_file((fs::path(target_.path) / old).string());
  ::rmdir(staging_.c_str());
  return names;
}

bool StagedOutputDirectory::clean_up() noexcept {
  // Listed first: removing entries while reading the directory may skip some.
  std::vector<std::string> paths;
  std::error_code ec;
  for (fs::directory_iterator it(staging_, ec), end; !ec && it != end; it.increment(ec))
    paths.push_back(it->path().string());
  for (const std::string& p : paths) discard_output_file(p);
  const bool gone = ::rmdir(staging_.c_str()) == 0 || errno == ENOENT;
  if (created_dir_) ::rmdir(target_.path.c_str());  // only when empty again
  return gone;
}

bool StagedOutputDirectory::abandon() noexcept {
  if (done_) return false;
  done_ = true;
  // The writer may create a file between the listing and the rmdir: list again. Once the
  // directory is gone its next file cannot be created.
  for (int attempt = 0; attempt < 1000 && !clean_up(); ++attempt) {
  }
  return true;
}

}  // namespace vsss
