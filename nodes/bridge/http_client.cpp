#include "nodes/bridge/http_client.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>

namespace holdwatch::bridge {

int tcp_connect(const std::string& host, int port, std::chrono::milliseconds timeout) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  if (inet_pton(AF_INET, host.c_str(), &a.sin_addr) != 1) {
    errno = EINVAL;
    return -1;
  }
  const int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return -1;
  timeval tv{};
  tv.tv_sec = static_cast<time_t>(timeout.count() / 1000);
  tv.tv_usec = static_cast<suseconds_t>((timeout.count() % 1000) * 1000);
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &tv, sizeof tv);
  if (connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    const int e = errno;
    close(fd);
    errno = e;
    return -1;
  }
  return fd;
}

namespace {
constexpr std::size_t kMaxResponseBytes = 16u << 20;

bool send_all(int fd, const std::string& data) {
  std::size_t sent = 0;
  while (sent < data.size()) {
    const ssize_t n = send(fd, data.data() + sent, data.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) return false;
    sent += static_cast<std::size_t>(n);
  }
  return true;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// Appends the chunks of a chunked body to `out`; false when a chunk size is not hex or a chunk
// runs past the end.
bool decode_chunked(const std::string& in, std::string* out) {
  std::size_t pos = 0;
  while (true) {
    const std::size_t eol = in.find("\r\n", pos);
    if (eol == std::string::npos) return false;
    std::string line = in.substr(pos, eol - pos);
    line.erase(std::min(line.find(';'), line.size()));  // chunk extensions
    if (line.empty() || line.size() > 15 || line.find_first_not_of("0123456789abcdefABCDEF") != std::string::npos) {
      return false;
    }
    const std::size_t size = std::stoull(line, nullptr, 16);
    pos = eol + 2;
    if (size == 0) return true;
    if (size > in.size() - pos) return false;
    out->append(in, pos, size);
    pos += size;
    if (in.compare(pos, 2, "\r\n") != 0) return false;
    pos += 2;
  }
}
}  // namespace

HttpResponse http_request(const std::string& host, int port, const std::string& method, const std::string& target,
                          const std::string& body, const std::string& content_type,
                          std::chrono::milliseconds timeout) {
  HttpResponse r;
  const int fd = tcp_connect(host, port, timeout);
  if (fd < 0) {
    r.error = "connect " + host + ":" + std::to_string(port) + ": " + std::strerror(errno);
    return r;
  }
  std::string req = method + " " + target + " HTTP/1.1\r\nHost: " + host + ":" + std::to_string(port) +
                    "\r\nConnection: close\r\nAccept: application/json\r\n";
  if (!body.empty() || method == "POST" || method == "PUT") {
    req += "Content-Type: " + content_type + "\r\nContent-Length: " + std::to_string(body.size()) + "\r\n";
  }
  req += "\r\n" + body;
  if (!send_all(fd, req)) {
    r.error = std::string("send: ") + std::strerror(errno);
    close(fd);
    return r;
  }
  std::string raw;
  char buf[8192];
  while (true) {
    const ssize_t n = recv(fd, buf, sizeof buf, 0);
    if (n < 0) {
      r.error = std::string("recv: ") + std::strerror(errno);
      break;
    }
    if (n == 0) break;
    raw.append(buf, static_cast<std::size_t>(n));
    // Signal K's REST answers are small; a peer that never stops sending is not a server.
    if (raw.size() > kMaxResponseBytes) {
      close(fd);
      r.error = "response larger than " + std::to_string(kMaxResponseBytes) + " bytes";
      return r;
    }
  }
  close(fd);
  HttpResponse parsed = parse_http_response(raw);
  if (parsed.status == 0 && !r.error.empty()) parsed.error = r.error;  // the recv error says more
  return parsed;
}

HttpResponse parse_http_response(const std::string& raw) {
  HttpResponse r;
  const std::size_t head_end = raw.find("\r\n\r\n");
  if (head_end == std::string::npos || raw.compare(0, 5, "HTTP/") != 0) {
    r.error = "no HTTP response";
    return r;
  }
  const std::size_t line_end = raw.find("\r\n");
  const std::size_t sp = raw.find(' ');
  if (sp == std::string::npos || sp + 4 > line_end || !std::isdigit(static_cast<unsigned char>(raw[sp + 1])) ||
      !std::isdigit(static_cast<unsigned char>(raw[sp + 2])) || !std::isdigit(static_cast<unsigned char>(raw[sp + 3]))) {
    r.error = "no HTTP status code";
    return r;
  }
  r.status = (raw[sp + 1] - '0') * 100 + (raw[sp + 2] - '0') * 10 + (raw[sp + 3] - '0');
  std::size_t pos = line_end + 2;
  while (pos < head_end) {
    const std::size_t eol = raw.find("\r\n", pos);
    const std::string line = raw.substr(pos, eol - pos);
    const std::size_t colon = line.find(':');
    if (colon != std::string::npos) {
      std::string value = line.substr(colon + 1);
      value.erase(0, value.find_first_not_of(' '));
      r.headers[lower(line.substr(0, colon))] = value;
    }
    pos = eol + 2;
  }
  const std::string payload = raw.substr(head_end + 4);
  if (lower(r.headers["transfer-encoding"]) == "chunked") {
    if (!decode_chunked(payload, &r.body)) r.error = "truncated or malformed chunked body";
  } else {
    r.body = payload;
  }
  return r;
}

}  // namespace holdwatch::bridge
