// The built-in page over plain HTTP on the live server's port: GET of each file with its media
// type, "/" as index.html, anything else 404, and the files built into the program whole.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <string>

#include "subtask/live/websocket_server.hpp"
#include "subtask/web/page.hpp"

namespace subtask::live {
namespace {

// The whole answer to `request` from 127.0.0.1:`port` (the server closes after it), or what
// came before a 30 s silence.
std::string ask(std::uint16_t port, const std::string& request) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  const timeval patience{30, 0};
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &patience, sizeof patience);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(port);
  to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  std::string answer;
  if (connect(fd, reinterpret_cast<const sockaddr*>(&to), sizeof to) == 0 &&
      send(fd, request.data(), request.size(), 0) == static_cast<ssize_t>(request.size())) {
    char buffer[65536];
    for (ssize_t n; (n = recv(fd, buffer, sizeof buffer, 0)) > 0;) answer.append(buffer, static_cast<std::size_t>(n));
  }
  close(fd);
  return answer;
}

std::string get(std::uint16_t port, const std::string& path, const std::string& method = "GET") {
  return ask(port, method + " " + path + " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n");
}

std::string body(const std::string& answer) { return answer.substr(answer.find("\r\n\r\n") + 4); }

TEST(PageServing, EachFileWithItsTypeAndNothingElse) {
  ServerOptions options;
  options.port = 0;
  options.files = web::page_files();
  WebSocketServer server(options, {});
  const std::string index = get(server.port(), "/");
  EXPECT_EQ(index.rfind("HTTP/1.1 200", 0), 0u) << index.substr(0, 200);
  EXPECT_NE(index.find("Content-Type: text/html; charset=utf-8"), std::string::npos);
  EXPECT_EQ(body(index), std::string(options.files[0].body));
  EXPECT_NE(body(index).find("<script src=\"app.js\"></script>"), std::string::npos);
  EXPECT_EQ(body(get(server.port(), "/index.html?session=x")), body(index));

  const std::string script = get(server.port(), "/app.js");
  EXPECT_NE(script.find("Content-Type: text/javascript"), std::string::npos);
  EXPECT_EQ(body(script), std::string(options.files[1].body));
  EXPECT_GT(body(script).size(), 100000u);  // three.js and the decoders, bundled

  for (const auto& [method, path] : {std::pair{"GET", "/nothing.js"}, {"GET", "/../CMakeLists.txt"}, {"POST", "/"}}) {
    const std::string answer = get(server.port(), path, method);
    EXPECT_EQ(answer.rfind("HTTP/1.1 404", 0), 0u) << method << " " << path << ": " << answer.substr(0, 200);
  }
}

}  // namespace
}  // namespace subtask::live
