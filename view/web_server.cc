#include "view/web_server.h"

#include <civetweb.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "view/page_files.h"

namespace swarm::view {
namespace {

// A message from the page is a command of a few dozen bytes.
constexpr size_t kMaxMessage = 4096;

WebServer* server_of(const mg_connection* conn) {
  return static_cast<WebServer*>(mg_get_user_data(mg_get_context(conn)));
}

int serve_file(mg_connection* conn, void*) {
  const mg_request_info* req = mg_get_request_info(conn);
  if (std::strcmp(req->request_method, "GET") != 0 && std::strcmp(req->request_method, "HEAD") != 0) {
    mg_send_http_error(conn, 405, "swarm_view serves its page read-only");
    return 405;
  }
  const PageFile* f = find_page_file(req->local_uri ? req->local_uri : "");
  if (!f) {
    mg_send_http_error(conn, 404, "not one of swarm_view's files");
    return 404;
  }
  mg_printf(conn,
            "HTTP/1.1 200 OK\r\nContent-Type: %s\r\nContent-Length: %zu\r\nCache-Control: no-store\r\n"
            "X-Content-Type-Options: nosniff\r\nConnection: close\r\n\r\n",
            f->type, f->body.size());
  if (std::strcmp(req->request_method, "GET") == 0) mg_write(conn, f->body.data(), f->body.size());
  return 200;
}

int ws_connect(const mg_connection* conn, void*) { return server_of(conn)->on_connect(conn); }
void ws_ready(mg_connection* conn, void*) { server_of(conn)->on_ready(conn); }
int ws_data(mg_connection* conn, int bits, char* data, size_t len, void*) {
  return server_of(conn)->on_data(conn, bits, data, len);
}
void ws_close(const mg_connection* conn, void*) { server_of(conn)->on_close(conn); }

// civetweb's own log lines (a bad request, a refused connection) are not the user's business.
int quiet_log(const mg_connection*, const char*) { return 1; }

}  // namespace

std::string WebServer::start(const std::string& bind, uint16_t port, Handlers handlers) {
  handlers_ = std::move(handlers);
  mg_init_library(MG_FEATURES_WEBSOCKET);
  const std::string ports = bind + ":" + std::to_string(port);
  // No document_root: civetweb serves no file of the disk, only ours.
  const char* options[] = {"listening_ports", ports.c_str(), "num_threads", "16",
                           "websocket_timeout_ms", "3600000", "enable_keep_alive", "no", nullptr};
  mg_callbacks callbacks;
  std::memset(&callbacks, 0, sizeof callbacks);
  callbacks.log_message = quiet_log;
  mg_init_data init{&callbacks, this, options};
  char text[256] = "";
  unsigned code = 0;
  mg_error_data error{&code, text, sizeof text};
  ctx_ = mg_start2(&init, &error);
  if (!ctx_) {
    mg_exit_library();
    std::string why = text;
    if (why.find("in use") != std::string::npos || why.find("bind") != std::string::npos ||
        errno == EADDRINUSE) {
      return ports + ": cannot listen there (" + why + "): the port is in use, or the address is not this host's";
    }
    return ports + ": cannot listen (" + why + ")";
  }
  mg_server_port sp[4];
  const int n = mg_get_server_ports(ctx_, 4, sp);
  port_ = n > 0 ? uint16_t(sp[0].port) : port;
  mg_set_request_handler(ctx_, "/", serve_file, nullptr);
  mg_set_websocket_handler(ctx_, "/ws", ws_connect, ws_ready, ws_data, ws_close, nullptr);
  return "";
}

void WebServer::stop() {
  if (!ctx_) return;
  mg_context* ctx = ctx_;
  {
    std::lock_guard<std::mutex> lock(mu_);
    handlers_ = {};
  }
  mg_stop(ctx);  // closes the connections, calling on_close for each
  ctx_ = nullptr;
  mg_exit_library();  // one for each start's mg_init_library: civetweb counts them
}

int WebServer::on_connect(const mg_connection*) { return 0; }  // 0: accept

void WebServer::on_ready(mg_connection* conn) {
  uint64_t id = 0;
  std::function<void(uint64_t)> opened;
  {
    std::lock_guard<std::mutex> lock(mu_);
    id = next_id_++;
    clients_[id] = conn;
    mg_set_user_connection_data(conn, reinterpret_cast<void*>(uintptr_t(id)));
    opened = handlers_.opened;
  }
  if (opened) opened(id);
}

int WebServer::on_data(mg_connection* conn, int bits, char* data, size_t len) {
  const int opcode = bits & 0xf;
  if (opcode == MG_WEBSOCKET_OPCODE_CONNECTION_CLOSE) return 0;
  if (opcode != MG_WEBSOCKET_OPCODE_TEXT || len > kMaxMessage) return 1;  // ignored
  const uint64_t id = uint64_t(uintptr_t(mg_get_user_connection_data(conn)));
  std::function<void(uint64_t, std::string_view)> message;
  {
    std::lock_guard<std::mutex> lock(mu_);
    message = handlers_.message;
  }
  if (message) message(id, std::string_view(data, len));
  return 1;  // 1: keep the connection
}

void WebServer::on_close(const mg_connection* conn) {
  const uint64_t id = uint64_t(uintptr_t(mg_get_user_connection_data(conn)));
  std::function<void(uint64_t)> closed;
  {
    std::lock_guard<std::mutex> lock(mu_);
    clients_.erase(id);
    closed = handlers_.closed;
  }
  if (closed && id) closed(id);
}

bool WebServer::send(uint64_t client, std::string_view text) {
  std::lock_guard<std::mutex> lock(mu_);
  const auto it = clients_.find(client);
  if (it == clients_.end()) return false;
  mg_lock_connection(it->second);
  const int n = mg_websocket_write(it->second, MG_WEBSOCKET_OPCODE_TEXT, text.data(), text.size());
  mg_unlock_connection(it->second);
  return n > 0;
}

}  // namespace swarm::view
