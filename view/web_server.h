#pragma once
// swarm_view's HTTP and WebSocket server, on civetweb (Debian's
// libcivetweb: one C library for both, a thread per connection): GET of
// the page's own files (view/page_files.h) and nothing else, and the page's
// WebSocket at /ws. The handlers run on civetweb's threads; send() may be
// called from any thread.

#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <string_view>
#include <unordered_map>

struct mg_context;
struct mg_connection;

namespace swarm::view {

class WebServer {
 public:
  struct Handlers {
    std::function<void(uint64_t client)> opened;
    std::function<void(uint64_t client, std::string_view text)> message;
    std::function<void(uint64_t client)> closed;
  };

  WebServer() = default;
  ~WebServer() { stop(); }
  WebServer(const WebServer&) = delete;
  WebServer& operator=(const WebServer&) = delete;

  // Listens on `bind`:`port` (0: a free port, see port()). "" or why not
  // ("127.0.0.1:8080: address in use").
  std::string start(const std::string& bind, uint16_t port, Handlers handlers);
  uint16_t port() const { return port_; }
  // A text message to one page; false when it has gone.
  bool send(uint64_t client, std::string_view text);
  // Closes every connection and stops listening (the handlers are not called after).
  void stop();

  // civetweb's callbacks, public for its C function pointers only.
  int on_connect(const mg_connection* conn);
  void on_ready(mg_connection* conn);
  int on_data(mg_connection* conn, int bits, char* data, size_t len);
  void on_close(const mg_connection* conn);

 private:
  mg_context* ctx_ = nullptr;
  uint16_t port_ = 0;
  Handlers handlers_;
  std::mutex mu_;  // guards clients_, and a connection while written to or closed
  uint64_t next_id_ = 1;
  std::unordered_map<uint64_t, mg_connection*> clients_;
};

}  // namespace swarm::view
