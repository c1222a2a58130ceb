#include "platform/staged_output_file.h"

#include <stdexcept>
#include <utility>

namespace vsss {

StagedOutputFile::StagedOutputFile(OutputTarget target, Unfinished unfinished, PartialName name)
    : target_(std::move(target)), unfinished_(unfinished) {
  // The final path first: an output that could never be published is refused before any work.
  check_output_file(target_);
  partial_ = claim_partial_file(target_, name);
}

StagedOutputFile::~StagedOutputFile() {
  if (!done_ && unfinished_ == Unfinished::Remove) discard();
}

void StagedOutputFile::publish() {
  if (done_) throw std::logic_error(target_.path + ": output already published or discarded");
  done_ = true;
  publish_output_file(partial_, target_);
}

void StagedOutputFile::discard() noexcept {
  done_ = true;
  discard_output_file(partial_, target_.companions);
}

}  // namespace vsss
