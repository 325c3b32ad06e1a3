// The IEC 61162 text parsers on arbitrary bytes: an IEC 61162-450 datagram (header, tag blocks,
// lines), each sentence through the IEC 61162-1 decoder and the ACN and HRM decoders, and the
// field parsers on each field. Every one must return a value or a reason, never crash.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "nodes/bridge/alert_sentences.hpp"
#include "nodes/bridge/iec61162_450.hpp"
#include "nodes/bridge/nmea0183.hpp"

namespace {

namespace nmea = holdwatch::bridge::nmea;
namespace iec450 = holdwatch::bridge::iec450;

void sentence(std::string_view line, bool require_checksum) {
  const nmea::Parsed<nmea::Sentence> s = nmea::decode(line, require_checksum);
  if (s.value) {
    for (const std::string& f : s.value->fields) {
      nmea::parse_int(f);
      nmea::parse_real(f);
      nmea::parse_time_of_day(f);
      nmea::unescape(f);
    }
    nmea::encoded_length(*s.value);
    nmea::decode_acn(*s.value);
    nmea::decode_hrm(*s.value);
  }
  nmea::decode_acn(line);
  nmea::decode_hrm(line);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 4096) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const nmea::Parsed<std::vector<iec450::Line>> lines = iec450::decode_datagram(text);
  if (lines.value) {
    for (const iec450::Line& l : *lines.value) {
      sentence(l.sentence, true);
      iec450::encode_tag_block(l.tag);
    }
  }
  if (!text.empty() && text[0] == '\\') {
    std::size_t consumed = 0;
    iec450::decode_tag_block(text, &consumed);
    if (consumed > text.size()) __builtin_trap();
  }
  // Each line of the input as a sentence, with and without the checksum required.
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(start, end - start + (end < text.size() ? 1 : 0));
    sentence(line, true);
    sentence(line, false);
    start = end + 1;
  }
  nmea::escape(text);
  nmea::unescape(text);
  return 0;
}
