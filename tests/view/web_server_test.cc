// swarm_view's server on loopback: its own files and nothing else, read
// only, a port in use said so, and a WebSocket both ways (civetweb's own
// client): the page's message arrives, ours reaches the page.
#include "view/web_server.h"

#include <civetweb.h>
#include <gtest/gtest.h>

#include <condition_variable>
#include <mutex>
#include <string>
#include <vector>

#include "view/page_files.h"

namespace swarm::view {
namespace {

// The status line and body of one request.
std::pair<int, std::string> request(uint16_t port, const std::string& method, const std::string& path) {
  char err[256] = "";
  mg_connection* c = mg_download("127.0.0.1", port, 0, err, sizeof err, "%s %s HTTP/1.0\r\nHost: x\r\n\r\n",
                                 method.c_str(), path.c_str());
  if (!c) return {-1, err};
  const int status = mg_get_response_info(c)->status_code;
  std::string body;
  char buf[4096];
  for (int n; (n = mg_read(c, buf, sizeof buf)) > 0;) body.append(buf, size_t(n));
  mg_close_connection(c);
  return {status, body};
}

struct Inbox {
  std::mutex mu;
  std::condition_variable cv;
  std::vector<std::string> got;
  void put(std::string s) {
    std::lock_guard<std::mutex> l(mu);
    got.push_back(std::move(s));
    cv.notify_all();
  }
  bool wait_for(size_t n) {
    std::unique_lock<std::mutex> l(mu);
    return cv.wait_for(l, std::chrono::seconds(10), [&] { return got.size() >= n; });
  }
};

TEST(WebServerTest, ServesItsOwnFilesOnlyAndReadOnly) {
  WebServer server;
  ASSERT_EQ(server.start("127.0.0.1", 0, {}), "");
  ASSERT_GT(server.port(), 0);
  const auto [status, body] = request(server.port(), "GET", "/");
  EXPECT_EQ(status, 200);
  EXPECT_EQ(body, find_page_file("/")->body);
  EXPECT_EQ(request(server.port(), "GET", "/view.js").second, find_page_file("/view.js")->body);
  EXPECT_EQ(request(server.port(), "GET", "/../CMakeLists.txt").first, 404);
  EXPECT_EQ(request(server.port(), "GET", "/etc/passwd").first, 404);
  EXPECT_EQ(request(server.port(), "POST", "/").first, 405);
}

TEST(WebServerTest, APortInUseIsSaidSo) {
  WebServer a, b;
  ASSERT_EQ(a.start("127.0.0.1", 0, {}), "");
  const std::string why = b.start("127.0.0.1", a.port(), {});
  EXPECT_NE(why.find("127.0.0.1:" + std::to_string(a.port())), std::string::npos) << why;
  EXPECT_NE(why.find("in use"), std::string::npos) << why;
}

Inbox* client_inbox = nullptr;
int on_client_data(mg_connection*, int bits, char* data, size_t len, void*) {
  if ((bits & 0xf) == MG_WEBSOCKET_OPCODE_TEXT) client_inbox->put(std::string(data, len));
  return 1;
}

TEST(WebServerTest, AWebSocketCarriesTheirCommandsAndOurFrames) {
  Inbox server_got, client_got;
  client_inbox = &client_got;
  std::mutex mu;
  std::condition_variable gone;
  std::vector<uint64_t> opened, closed;
  WebServer server;
  WebServer::Handlers h;
  h.opened = [&](uint64_t id) {
    std::lock_guard<std::mutex> l(mu);
    opened.push_back(id);
  };
  h.message = [&](uint64_t id, std::string_view text) { server_got.put(std::to_string(id) + ":" + std::string(text)); };
  h.closed = [&](uint64_t id) {
    std::lock_guard<std::mutex> l(mu);
    closed.push_back(id);
    gone.notify_all();
  };
  ASSERT_EQ(server.start("127.0.0.1", 0, h), "");
  char err[256] = "";
  mg_connection* c = mg_connect_websocket_client("127.0.0.1", server.port(), 0, err, sizeof err, "/ws", nullptr,
                                                 on_client_data, nullptr, nullptr);
  ASSERT_NE(c, nullptr) << err;
  const std::string cmd = R"({"cmd":"pause"})";
  mg_websocket_client_write(c, MG_WEBSOCKET_OPCODE_TEXT, cmd.data(), cmd.size());
  ASSERT_TRUE(server_got.wait_for(1));
  uint64_t id = 0;
  {
    std::lock_guard<std::mutex> l(mu);
    ASSERT_EQ(opened.size(), 1u);
    id = opened[0];
  }
  EXPECT_EQ(server_got.got[0], std::to_string(id) + ":" + cmd);
  EXPECT_TRUE(server.send(id, R"({"kind":"frame"})"));
  ASSERT_TRUE(client_got.wait_for(1));
  EXPECT_EQ(client_got.got[0], R"({"kind":"frame"})");
  EXPECT_FALSE(server.send(id + 100, "nobody"));
  mg_close_connection(c);
  {
    std::unique_lock<std::mutex> l(mu);
    ASSERT_TRUE(gone.wait_for(l, std::chrono::seconds(10), [&] { return !closed.empty(); }));
    EXPECT_EQ(closed, std::vector<uint64_t>{id});
  }
  server.stop();
  client_inbox = nullptr;
}

}  // namespace
}  // namespace swarm::view
