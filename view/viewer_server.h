// The viewer's HTTP server: serves ViewerApi (viewer_api.h) on one address and port, answering
// every GET with the API's response and anything else with a JSON error. cpp-httplib stays in
// viewer_server.cpp.
#pragma once
#include <memory>
#include <string>

#include "view/loaded_log.h"

namespace httplib {
class Server;
}

namespace vsss::view {

class ViewerApi;

struct ServerOptions {
  // Loopback unless the user says otherwise: the viewer is for this machine's browser.
  std::string bind_address = "127.0.0.1";
  int port = 0;  // 0: the kernel picks a free one (port() says which)
  // Request threads. A browser keeps a few connections open and --follow's page holds one in a
  // long poll, so there are more than the cores.
  int threads = 16;
};

// Makes `server` answer every request as the viewer does, from `api` (which must outlive it): its
// routes, error bodies and request limits, but no socket, thread or timeout setting. ViewerServer
// calls it; fuzz/viewer_http_fuzzer.cpp calls it too, to feed httplib's request parsing and the
// API the very way a connection does, without one.
void serve_api(httplib::Server& server, const ViewerApi& api);

class ViewerServer {
 public:
  // Binds at once; throws std::runtime_error naming the address when it cannot.
  ViewerServer(const LogSource& source, const ServerOptions& options);
  ~ViewerServer();
  ViewerServer(const ViewerServer&) = delete;
  ViewerServer& operator=(const ViewerServer&) = delete;

  int port() const;
  // http://ADDRESS:PORT/ (an IPv6 address in brackets).
  std::string url() const;
  // Serves until stop() is called (from any thread).
  void run();
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vsss::view
