// An output file written under PATH.partial (platform/output_path.h: partial_path) and renamed
// onto PATH once complete
// (platform/output_path.h has the rule for what may be at PATH): PATH never holds a half-written
// file, and an earlier output there is replaced, with --force, only by a complete one.
#pragma once
#include <string>

#include "platform/output_path.h"

namespace vsss {

class StagedOutputFile {
 public:
  // What becomes of the partial file when the output is not published: a half-drawn image is
  // worth nothing (Remove); a match log cut short still holds a match (Keep).
  enum class Unfinished { Remove, Keep };

  // Checks the target and claims PATH.partial (throws as output_path.h says).
  StagedOutputFile(OutputTarget target, Unfinished unfinished,
                   PartialName name = PartialName::Suffix);
  ~StagedOutputFile();  // not published: the partial file is removed or kept, as asked
  StagedOutputFile(const StagedOutputFile&) = delete;
  StagedOutputFile& operator=(const StagedOutputFile&) = delete;

  const OutputTarget& target() const { return target_; }
  // Where to write: PATH.partial.
  const std::string& path() const { return partial_; }

  // Renames the partial file onto PATH (publish_output_file); throws, keeping the partial file
  // whatever Unfinished says, when that fails. At most once.
  void publish();
  // Removes the partial file now (and its companions), whatever Unfinished says.
  void discard() noexcept;

 private:
  OutputTarget target_;
  std::string partial_;
  Unfinished unfinished_;
  bool done_ = false;
};

}  // namespace vsss
