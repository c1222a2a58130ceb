#include "platform/staged_output_directory.h"

#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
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
}

StagedOutputDirectory::~StagedOutputDirectory() {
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
  if (done_) throw std::logic_error(target_.path + ": output already published");
  done_ = true;
  const std::vector<std::string> names = staged_names();
  const auto target_of = [&](const std::string& name) {
    return OutputTarget{target_.option, (fs::path(target_.path) / name).string(), target_.force,
                        target_.companions};
  };
  for (const std::string& name : names) {
    try {
      check_output_file(target_of(name));
    } catch (const std::runtime_error& e) {
      // Nothing was moved yet: DIR stays as it was, and the files just written go.
      clean_up();
      throw std::runtime_error(std::string(e.what()) + "; nothing was written into " +
                               target_.path);
    }
  }
  for (const std::string& name : names)
    publish_output_file((fs::path(staging_) / name).string(), target_of(name));
  ::rmdir(staging_.c_str());
  return names;
}

void StagedOutputDirectory::clean_up() noexcept {
  // Listed first: removing entries while reading the directory may skip some.
  std::vector<std::string> paths;
  std::error_code ec;
  for (fs::directory_iterator it(staging_, ec), end; !ec && it != end; it.increment(ec))
    paths.push_back(it->path().string());
  for (const std::string& p : paths) discard_output_file(p);
  ::rmdir(staging_.c_str());
  if (created_dir_) ::rmdir(target_.path.c_str());  // only when empty again
}

}  // namespace vsss
