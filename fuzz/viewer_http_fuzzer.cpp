// Fuzz target: the bytes a client sends the viewer's server (`vsss view`, docs/viewer.md): one or
// more HTTP requests, as they arrive on a kept-alive connection. They go through cpp-httplib's own
// request parsing (request line, headers, percent-decoding, the query, ranges) and the viewer's
// routes and API (view::serve_api, the very set-up ViewerServer gives its server), over a small
// match log of the project's test data, with no socket: httplib's Server::process_request reads
// from a stream that holds the input and writes the answer to a string.
//
// Besides "no finding", every answer must be one the API documents: a status below 500 (the log is
// intact, so a 500 would be an exception escaping where none should), a 4xx's body the JSON error
// {"error": text, "status": the same status}, a 200's JSON body valid JSON, and any other body
// exactly one of the page's built-in files, so that no request reaches a file outside them.
#include <httplib.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "fuzz/fuzz_check.h"
#include "view/view.h"

namespace {

using vsss::fuzz::require;

// A connection's bytes: reads give the input, writes collect the answers.
class InputStream final : public httplib::Stream {
 public:
  explicit InputStream(std::string_view input) : input_(input) {}

  bool is_readable() const override { return true; }
  bool is_writable() const override { return true; }
  ssize_t read(char* ptr, size_t size) override {
    const std::size_t n = std::min(size, input_.size() - position_);
    std::memcpy(ptr, input_.data() + position_, n);
    position_ += n;
    return static_cast<ssize_t>(n);
  }
  ssize_t write(const char* ptr, size_t size) override {
    output_.append(ptr, size);
    return static_cast<ssize_t>(size);
  }
  void get_remote_ip_and_port(std::string& ip, int& port) const override {
    ip = "127.0.0.1";
    port = 50000;
  }
  void get_local_ip_and_port(std::string& ip, int& port) const override {
    ip = "127.0.0.1";
    port = 8080;
  }
  socket_t socket() const override { return INVALID_SOCKET; }

  bool exhausted() const { return position_ >= input_.size(); }
  // The answers written since the last call.
  std::string take_output() { return std::exchange(output_, {}); }

 private:
  std::string_view input_;
  std::size_t position_ = 0;
  std::string output_;
};

// httplib's server with its per-request entry point opened: what the connection loop calls.
class ConnectionlessServer final : public httplib::Server {
 public:
  // httplib writes a body from its content provider only while the server has a listening socket
  // (it stops writing when that is closed, at shutdown): one that is never bound stands in.
  ConnectionlessServer() { svr_sock_ = ::socket(AF_INET, SOCK_STREAM, 0); }
  bool serve_one(httplib::Stream& stream, bool& connection_closed) {
    return process_request(stream, false, connection_closed, nullptr);
  }
};

struct Viewer {
  Viewer() : source(vsss::view::LoadedLog::open(VSSS_FUZZ_VIEWER_LOG)), api(source) {
    vsss::view::serve_api(server, api);
  }
  vsss::view::FixedLog source;
  vsss::view::ViewerApi api;
  ConnectionlessServer server;
};

bool is_page_file(std::string_view body) {
  for (const vsss::view::PageAsset& a : vsss::view::page_assets())
    if (body == a.body) return true;
  return false;
}

// One answer as httplib wrote it: status line, headers, body (a HEAD's has none). The viewer
// answers whole, whatever Range is asked for, so every body is checked whole.
void check_answer(std::string_view answer) {
  // Before the answer to a request that expects to send a body, httplib says go on.
  constexpr std::string_view kContinue = "HTTP/1.1 100 Continue\r\n\r\n";
  if (answer.substr(0, kContinue.size()) == kContinue) answer.remove_prefix(kContinue.size());
  const std::size_t head_end = answer.find("\r\n\r\n");
  require(answer.substr(0, 9) == "HTTP/1.1 " && head_end != std::string_view::npos,
          "an answer starts with a status line and has headers");
  const int status = std::atoi(std::string(answer.substr(9, 3)).c_str());
  require(status >= 200 && status < 500, "no request of an intact log gets a 5xx");
  const std::string_view head(answer.data(), head_end);
  const std::string_view body = answer.substr(head_end + 4);
  const std::size_t length_at = head.find("\r\nContent-Length: ");
  if (body.empty() || length_at == std::string_view::npos) return;
  require(
      std::strtoull(std::string(head.substr(length_at + 18)).c_str(), nullptr, 10) == body.size(),
      "an answer's body is as long as it says");
  const bool json = head.find("\r\nContent-Type: application/json") != std::string_view::npos;
  if (status >= 400) {
    require(json, "an error is answered in JSON");
    const auto j = nlohmann::json::parse(body, nullptr, false);
    require(j.is_object() && j.contains("error") && j["error"].is_string() &&
                j.value("status", 0) == status,
            "an error's body is {\"error\": text, \"status\": its status}");
  } else if (json) {
    require(nlohmann::json::accept(body), "a JSON answer is valid JSON");
  } else {
    require(is_page_file(body), "any other answer is one of the page's own files");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static Viewer viewer;
  InputStream stream(std::string_view(reinterpret_cast<const char*>(data), size));
  // As a kept-alive connection: requests one after the other until the input ends or httplib
  // closes the connection (a bounded number, as a connection's count is).
  bool closed = false;
  for (int request = 0; request < 2 && !closed && !stream.exhausted(); ++request) {
    const bool served = viewer.server.serve_one(stream, closed);
    const std::string answer = stream.take_output();
    if (!answer.empty()) check_answer(answer);
    if (!served) break;
  }
  return 0;
}
