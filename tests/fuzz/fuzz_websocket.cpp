// WebSocket frames as the Signal K stream client reads them: FrameReader on any server bytes,
// fed in two parts (split by the first byte) so that frames arrive cut at any point.
#include <cstddef>
#include <algorithm>
#include <cstdint>
#include <optional>

#include "nodes/bridge/websocket_client.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  using holdwatch::bridge::FrameReader;
  FrameReader reader;
  const std::size_t split = std::min<std::size_t>(data[0], size - 1);
  const char* bytes = reinterpret_cast<const char*>(data + 1);
  std::size_t total = 0;
  auto drain = [&] {
    while (const std::optional<FrameReader::Event> e = reader.next()) {
      total += e->payload.size();
      if (e->payload.size() > FrameReader::kMaxMessageBytes) __builtin_trap();
    }
  };
  reader.append(bytes, split);
  drain();
  reader.append(bytes + split, size - 1 - split);
  drain();
  if (total > size) __builtin_trap();  // no event carries bytes that were not sent
  return 0;
}
