// A minimal HTTP/1.1 client over a POSIX TCP socket, for the Signal K REST API on 127.0.0.1.
// One request per connection (Connection: close); Content-Length and chunked bodies are read.
// Plain HTTP only; no redirects, no TLS.
#pragma once

#include <chrono>
#include <map>
#include <string>

namespace holdwatch::bridge {

struct HttpResponse {
  int status = 0;  ///< 0: no response (connect/read failure; see error)
  std::map<std::string, std::string> headers;  ///< names lower-cased
  std::string body;
  std::string error;
};

/// Parses a whole response as read off the connection (status line, headers, a Content-Length
/// or chunked body). Sets `error` (status 0) when it is not an HTTP response, and `error` with
/// the status kept when the body is malformed or cut short.
HttpResponse parse_http_response(const std::string& raw);

/// Connects to host:port (an IPv4 address), sends the request and reads the whole response.
HttpResponse http_request(const std::string& host, int port, const std::string& method, const std::string& target,
                          const std::string& body = {}, const std::string& content_type = "application/json",
                          std::chrono::milliseconds timeout = std::chrono::milliseconds(5000));

/// Opens a TCP connection to host:port with a send/receive timeout; -1 (and errno) on failure.
int tcp_connect(const std::string& host, int port, std::chrono::milliseconds timeout);

}  // namespace holdwatch::bridge
