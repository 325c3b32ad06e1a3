// The Signal K client's stream parsers without a server: HTTP responses (parse_http_response)
// and WebSocket frames (FrameReader), including the damaged and hostile inputs fuzzing covers.
#include <gtest/gtest.h>

#include <string>

#include "nodes/bridge/http_client.hpp"
#include "nodes/bridge/websocket_client.hpp"

namespace holdwatch::bridge {
namespace {

TEST(HttpResponseParsing, StatusHeadersAndBodies) {
  const HttpResponse r = parse_http_response("HTTP/1.1 201 Created\r\nContent-Type: application/json\r\n\r\n{}");
  EXPECT_EQ(r.status, 201);
  EXPECT_EQ(r.headers.at("content-type"), "application/json");
  EXPECT_EQ(r.body, "{}");
  EXPECT_EQ(r.error, "");
  const HttpResponse c = parse_http_response(
      "HTTP/1.1 200 OK\r\nTransfer-Encoding: chunked\r\n\r\n3\r\nabc\r\n2;x=y\r\nde\r\n0\r\n\r\n");
  EXPECT_EQ(c.body, "abcde");
  EXPECT_EQ(c.error, "");
}

TEST(HttpResponseParsing, DamagedResponsesAreErrors) {
  EXPECT_EQ(parse_http_response("").error, "no HTTP response");
  EXPECT_EQ(parse_http_response("HTTP/1.1 200 OK\r\n").error, "no HTTP response");
  const HttpResponse no_status = parse_http_response("HTTP/1.1\r\n\r\n");
  EXPECT_EQ(no_status.status, 0);
  EXPECT_EQ(no_status.error, "no HTTP status code");
  // A chunk size beyond the body (once a wrap-around past the end of the buffer), a size that is
  // not hex, a chunk without its CRLF, and a body cut short.
  for (const char* body : {"ffffffffffffffff\r\nabc\r\n0\r\n\r\n", "zz\r\nabc\r\n0\r\n\r\n", "3\r\nabcX\r\n0\r\n\r\n",
                           "10\r\nabc"}) {
    const HttpResponse r = parse_http_response(std::string("HTTP/1.1 200 OK\r\nTransfer-Encoding: chunked\r\n\r\n") + body);
    EXPECT_EQ(r.status, 200) << body;
    EXPECT_EQ(r.error, "truncated or malformed chunked body") << body;
  }
}

std::string frame(int opcode, const std::string& payload, bool fin = true) {
  std::string f(1, static_cast<char>((fin ? 0x80 : 0) | opcode));
  if (payload.size() < 126) {
    f += static_cast<char>(payload.size());
  } else {
    f += static_cast<char>(126);
    f += static_cast<char>(payload.size() >> 8);
    f += static_cast<char>(payload.size() & 0xFF);
  }
  return f + payload;
}

TEST(WebSocketFrames, TextFragmentsPingsAndClose) {
  FrameReader r;
  const std::string long_text(300, 'x');
  const std::string bytes = frame(0x1, "{\"a\":", false) + frame(0x9, "p") + frame(0x0, "1}") +
                            frame(0x1, long_text) + frame(0x8, "");
  // Byte by byte: nothing comes out before its frame is complete.
  std::vector<FrameReader::Event> events;
  for (char c : bytes) {
    r.append(&c, 1);
    while (auto e = r.next()) events.push_back(*e);
  }
  ASSERT_EQ(events.size(), 4u);
  EXPECT_EQ(events[0].kind, FrameReader::Event::Kind::kPing);
  EXPECT_EQ(events[1].kind, FrameReader::Event::Kind::kText);
  EXPECT_EQ(events[1].payload, "{\"a\":1}");
  EXPECT_EQ(events[2].payload, long_text);
  EXPECT_EQ(events[3].kind, FrameReader::Event::Kind::kClose);
  EXPECT_EQ(r.error(), "");
  EXPECT_FALSE(r.mid_frame());
}

TEST(WebSocketFrames, HostileFramesAreProtocolErrors) {
  auto error_of = [](const std::string& bytes) {
    FrameReader r;
    r.append(bytes.data(), bytes.size());
    while (r.next()) {
    }
    return r.error();
  };
  // A 2^63-byte frame: refused from its header, nothing buffered for it.
  EXPECT_EQ(error_of(std::string("\x81\x7f\x80\x00\x00\x00\x00\x00\x00\x00", 10)),
            "a message longer than 16777216 bytes");
  EXPECT_EQ(error_of(std::string("\xc1\x00", 2)), "a frame with reserved bits set (no extension was agreed)");
  EXPECT_EQ(error_of(std::string("\x83\x00", 2)), "a frame of reserved opcode 3");
  EXPECT_EQ(error_of(std::string("\x09\x00", 2)), "a fragmented or oversized control frame");
  EXPECT_EQ(error_of(frame(0x0, "x")), "a continuation frame without a message to continue");
  EXPECT_EQ(error_of(frame(0x1, "a", false) + frame(0x1, "b")), "a new message inside a fragmented one");
}

}  // namespace
}  // namespace holdwatch::bridge
