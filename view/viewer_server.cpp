#include "view/viewer_server.h"

#include <fmt/core.h>
#include <httplib.h>

#include <algorithm>
#include <stdexcept>

#include "view/viewer_api.h"

namespace vsss::view {

struct ViewerServer::Impl {
  Impl(const LogSource& source, const ServerOptions& o) : api(source), options(o) {}
  ViewerApi api;
  ServerOptions options;
  httplib::Server server;
  int port = 0;
};

namespace {

// The viewer answers whole: a Range header is ignored, as RFC 9110 lets a server do. httplib 0.11
// would cut any answer to the ranges asked for, errors too, and keep our status (a 200 of part
// of a body); it parses them into the request before routing and hands handlers the request as
// const, of an object that is not const (a local of its request loop), so clearing them is
// defined.
void serve_whole(const httplib::Request& req) {
  const_cast<httplib::Request&>(req).ranges.clear();
}

void answer(httplib::Response& res, const ApiResponse& a) {
  res.status = a.status;
  // Through a content provider of known length, which httplib sends as it is: a body set
  // directly it compresses (brotli, for any browser) at a cost of 40 ms a frame and 110 ms for
  // viewer.js here, for bytes that never leave the machine.
  // httplib asks for the ranges of a Range header as they are, past the body's end too (found by
  // fuzz/viewer_http_fuzzer: "bytes=0-99,200-299" on a 70-byte answer read the heap beyond it):
  // only the body's own bytes are given, and a request for more ends the connection.
  auto body = std::make_shared<const std::string>(a.body);
  res.set_content_provider(body->size(), a.content_type.c_str(),
                           [body](std::size_t offset, std::size_t length, httplib::DataSink& sink) {
                             if (offset >= body->size()) return false;
                             return sink.write(body->data() + offset,
                                               std::min(length, body->size() - offset));
                           });
  // A followed log changes under the same URLs; and nothing here is worth a stale answer.
  res.set_header("Cache-Control", "no-store");
}

}  // namespace

void serve_api(httplib::Server& s, const ViewerApi& api) {
  // The API's answers are computed from the request line alone: a body is never read.
  s.set_payload_max_length(4096);
  s.Get(".*", [&api](const httplib::Request& req, httplib::Response& res) {
    serve_whole(req);
    QueryParams params(req.params.begin(), req.params.end());
    answer(res, api.get(req.path, params));
  });
  const auto refuse = [](const httplib::Request& req, httplib::Response& res) {
    serve_whole(req);
    answer(res, error_response(
                    405, fmt::format("{} is not served: the viewer answers GET only", req.method)));
  };
  s.Post(".*", refuse);
  s.Put(".*", refuse);
  s.Patch(".*", refuse);
  s.Delete(".*", refuse);
  s.Options(".*", refuse);
  // What httplib refuses on its own (a request line too long, a malformed request) gets a JSON
  // body like every other error.
  s.set_error_handler([](const httplib::Request& req, httplib::Response& res) {
    if (!res.body.empty() || res.content_length_ > 0) return;  // the API's own answer
    serve_whole(req);
    answer(res, error_response(res.status,
                               res.status == 414
                                   ? std::string("the request's URL is too long")
                                   : fmt::format("the request was refused (HTTP {})", res.status)));
  });
}

ViewerServer::ViewerServer(const LogSource& source, const ServerOptions& options)
    : impl_(std::make_unique<Impl>(source, options)) {
  httplib::Server& s = impl_->server;
  const int threads = options.threads;
  s.new_task_queue = [threads] { return new httplib::ThreadPool(static_cast<size_t>(threads)); };
  // SO_REUSEADDR only: httplib's default adds SO_REUSEPORT, with which a second viewer could
  // bind a port in use and the kernel would share the connections between the two.
  s.set_socket_options([](socket_t sock) {
    int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, reinterpret_cast<const void*>(&yes), sizeof yes);
  });
  // httplib writes an answer's headers and body apart; on a kept-alive connection Nagle's
  // algorithm then holds the body until the browser's delayed ACK, 40 ms a request.
  s.set_tcp_nodelay(true);
  s.set_read_timeout(5, 0);
  // One connection for as many requests as a session makes (httplib's default closes it after 5).
  s.set_keep_alive_max_count(100000);
  s.set_write_timeout(5, 0);
  serve_api(s, impl_->api);
  impl_->port = options.port == 0
                    ? s.bind_to_any_port(options.bind_address)
                    : (s.bind_to_port(options.bind_address, options.port) ? options.port : -1);
  if (impl_->port <= 0)
    throw std::runtime_error(
        fmt::format("cannot listen on {} port {}", options.bind_address, options.port));
}

ViewerServer::~ViewerServer() {
  stop();
}

int ViewerServer::port() const {
  return impl_->port;
}

std::string ViewerServer::url() const {
  const std::string& a = impl_->options.bind_address;
  const bool v6 = a.find(':') != std::string::npos;
  return fmt::format("http://{}{}{}:{}/", v6 ? "[" : "", a, v6 ? "]" : "", impl_->port);
}

void ViewerServer::run() {
  impl_->server.listen_after_bind();
}

void ViewerServer::stop() {
  impl_->server.stop();
}

}  // namespace vsss::view
