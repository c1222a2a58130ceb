// A directory output (a report) whose files are written into a staging directory inside it,
// DIR/partial-XXXXXX, and moved into DIR only once all are written, each checked first as
// platform/output_path.h says: an existing DIR is used only when empty, or with --force, and
// then only the files written replace theirs; nothing else in DIR is touched. A run that fails
// leaves DIR as it was; one that is killed leaves the staging directory, named so that it is
// found.
#pragma once
#include <string>
#include <vector>

#include "platform/output_path.h"

namespace vsss {

class StagedOutputDirectory {
 public:
  // check_output_directory; creates DIR when absent, then the staging directory in it.
  explicit StagedOutputDirectory(OutputTarget target);
  // Not published: removes the staging directory's files and itself, and DIR when this created
  // it and it is empty again.
  ~StagedOutputDirectory();
  StagedOutputDirectory(const StagedOutputDirectory&) = delete;
  StagedOutputDirectory& operator=(const StagedOutputDirectory&) = delete;

  // Where to write the files.
  const std::string& path() const { return staging_; }

  // Moves every file of the staging directory into DIR: all are checked first (nothing is moved
  // when one may not be), then each is renamed; removes the staging directory. Returns the
  // names moved, sorted. Throws (leaving what is not yet moved in the staging directory, which is
  // then kept) on any error. At most once.
  std::vector<std::string> publish();

 private:
  std::vector<std::string> staged_names() const;
  void clean_up() noexcept;

  OutputTarget target_;
  std::string staging_;
  bool created_dir_ = false;
  bool done_ = false;
};

}  // namespace vsss
