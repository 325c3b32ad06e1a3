// A minimal RFC 6455 WebSocket client over a POSIX TCP socket (text frames only), enough for
// the Signal K delta stream on 127.0.0.1: client frames are masked, pings are answered, a close
// frame ends the connection. No TLS, no extensions (no permessage-deflate is offered).
#pragma once

#include <chrono>
#include <optional>
#include <string>

namespace holdwatch::bridge {

/// Splits the bytes a server sent into frames and whole text messages (RFC 6455), without the
/// socket: fragments are joined, masked frames unmasked, pings and closes reported. A frame or
/// message over kMaxMessageBytes, a reserved bit or opcode, or a continuation out of place is a
/// protocol error; the stream cannot be read further after one.
class FrameReader {
 public:
  static constexpr std::size_t kMaxMessageBytes = 16u << 20;
  struct Event {
    enum class Kind { kText, kPing, kPong, kClose };
    Kind kind = Kind::kText;
    std::string payload;
  };
  void append(const char* data, std::size_t n) { buffer_.append(data, n); }
  /// The next event, or nullopt when more bytes are needed or on a protocol error (`error`).
  std::optional<Event> next();
  /// Bytes of an unfinished frame are buffered.
  bool mid_frame() const { return !buffer_.empty(); }
  const std::string& error() const { return error_; }

 private:
  std::string buffer_;
  std::string message_;      ///< fragments of a text message so far
  bool in_message_ = false;  ///< a text frame without FIN was read
  std::string error_;
};

class WebSocketClient {
 public:
  WebSocketClient() = default;
  ~WebSocketClient();
  WebSocketClient(const WebSocketClient&) = delete;
  WebSocketClient& operator=(const WebSocketClient&) = delete;

  /// Connects and performs the upgrade handshake; false with `error()` on failure.
  bool connect(const std::string& host, int port, const std::string& target,
               std::chrono::milliseconds timeout = std::chrono::milliseconds(5000));
  bool connected() const { return fd_ >= 0; }
  bool send_text(const std::string& text);
  /// Next text message, waiting up to `timeout`; nullopt on timeout or when the peer closed.
  std::optional<std::string> receive_text(std::chrono::milliseconds timeout);
  void close();
  const std::string& error() const { return error_; }

 private:
  bool send_frame(int opcode, const std::string& payload);
  bool read_exact(std::size_t n, std::string* out, std::chrono::steady_clock::time_point deadline);
  /// Waits until `deadline` for bytes and hands them to reader_; false on timeout or EOF.
  bool fill(std::chrono::steady_clock::time_point deadline);

  int fd_ = -1;
  std::string buffer_;  ///< handshake bytes received but not yet consumed
  FrameReader reader_;
  std::string error_;
  unsigned rng_ = 0x9E3779B9u;  ///< masking keys (RFC 6455 asks for unpredictability from proxies)
};

}  // namespace holdwatch::bridge
