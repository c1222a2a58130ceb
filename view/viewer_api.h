// The viewer's JSON API (docs/viewer.md) as a function of a request: path and query in, status,
// type and body out. No HTTP here (viewer_server.h carries it), so that every endpoint and every
// bad request is answered the same way whatever transports it, and the page's assets are served
// from the binary only, by exact name: nothing is ever read from the file system.
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "view/loaded_log.h"

namespace vsss::view {

struct ApiResponse {
  int status = 200;
  std::string content_type = "application/json";
  std::string body;
};

// The query's parameters in the order given; a name may repeat (which is refused).
using QueryParams = std::vector<std::pair<std::string, std::string>>;

// The longest query the API reads (in bytes of its decoded parameters); longer is a 414.
inline constexpr std::size_t kMaxQueryBytes = 1024;
// The most frames /api/frames answers at once.
inline constexpr int kMaxFramesPerRequest = 240;
// The longest /api/wait holds a request, milliseconds: a long poll, answered at the latest then.
inline constexpr std::int64_t kMaxWaitMs = 10'000;

// {"error": message, "status": status}, for every refused request.
ApiResponse error_response(int status, const std::string& message);

class ViewerApi {
 public:
  explicit ViewerApi(const LogSource& source) : source_(source) {}

  // A GET of `path` (already percent-decoded by the transport) with `query`.
  ApiResponse get(const std::string& path, const QueryParams& query) const;

 private:
  const LogSource& source_;
};

}  // namespace vsss::view
