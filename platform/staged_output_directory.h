// A directory output (a report) whose files are written into a staging directory inside it,
// DIR/partial-XXXXXX, and moved into DIR only once all are written, each checked first as
// platform/output_path.h says: an existing DIR is used only when empty, or with --force, and
// then only the files written replace theirs. DIR/.vsss-files lists what was published; a later
// --force run into DIR removes the files of that list it does not write again (a report of fewer
// goals leaves no snapshot of the earlier one's last goal), and nothing else in DIR is touched.
// A run that fails leaves DIR as it was, and so does one interrupted by a signal that abandon()s
// it; one that is killed (SIGKILL) leaves the staging directory, named so that it is found.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "platform/output_path.h"
#include "platform/termination_cleanup.h"

namespace vsss {

class StagedOutputDirectory {
 public:
  // check_output_directory; creates DIR when absent, then the staging directory in it. From
  // then on until published, SIGINT, SIGTERM or SIGHUP abandon() it and exit the program (128 +
  // the signal): construct it before the program starts any thread.
  explicit StagedOutputDirectory(OutputTarget target);
  // Not published: removes the staging directory's files and itself, and DIR when this created
  // it and it is empty again.
  ~StagedOutputDirectory();
  StagedOutputDirectory(const StagedOutputDirectory&) = delete;
  StagedOutputDirectory& operator=(const StagedOutputDirectory&) = delete;

  // Where to write the files.
  const std::string& path() const { return staging_; }

  // Moves every file of the staging directory into DIR: all are checked first (nothing is moved
  // when one may not be), then each is renamed, and DIR/.vsss-files written; then removes the
  // files the previous DIR/.vsss-files listed that were not written again, and the staging
  // directory. Returns the names moved, sorted (not .vsss-files). Throws (leaving what is not yet
  // moved in the staging directory, which is then kept) on any error. At most once.
  std::vector<std::string> publish();

  // The list of what was published, in DIR.
  static constexpr const char* kManifestName = ".vsss-files";

 private:
  std::vector<std::string> staged_names() const;
  std::vector<std::string> publish_now();
  // True when the staging directory is gone.
  bool clean_up() noexcept;
  // What the destructor does, from the signal's thread while files may still be written into
  // the staging directory: retried until it is gone. Never at the same time as publish(). False
  // when published already.
  bool abandon() noexcept;

  OutputTarget target_;
  std::string staging_;
  bool created_dir_ = false;
  bool done_ = false;
  std::unique_ptr<TerminationCleanup> on_signal_;
};

}  // namespace vsss
