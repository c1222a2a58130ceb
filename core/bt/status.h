// The three results of a behaviour-tree node (the source design's TRUE, FALSE and RUNNING).
#pragma once
#include <cstdint>
#include <optional>
#include <string_view>

namespace vsss::bt {

enum class Status : std::uint8_t { Success = 0, Failure = 1, Running = 2 };

constexpr std::string_view to_string(Status s) {
  switch (s) {
    case Status::Success: return "SUCCESS";
    case Status::Failure: return "FAILURE";
    case Status::Running: return "RUNNING";
  }
  return "?";
}

constexpr std::optional<Status> status_from_string(std::string_view s) {
  if (s == "SUCCESS") return Status::Success;
  if (s == "FAILURE") return Status::Failure;
  if (s == "RUNNING") return Status::Running;
  return std::nullopt;
}

}  // namespace vsss::bt
