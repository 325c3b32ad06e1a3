// A structural check of a whole ROS bag (format 2.0) before the rosbag library reads it.
//
// rosbag trusts the file: an index entry that points into the middle of a chunk, a connection id
// that was never declared or a chunk whose size field lies makes it read out of bounds and crash
// (seen: SIGSEGV in Bag::readHeaderFromBuffer on a bag with a few flipped bytes). This check
// walks every record and verifies what rosbag relies on, so that rosbag only ever sees a bag it
// can read:
//  * version line and file header record (index position, connection and chunk counts);
//  * every record between the header and the index (chunks and their index data records) lies
//    inside the file and has well-formed header fields;
//  * every chunk decompresses (none / lz4 / bz2) to exactly its declared size, and its inner
//    records (connections, message data) tile it exactly;
//  * every index entry points at a message data record of its connection inside its chunk;
//  * the connection records (type and md5sum present) and chunk info records at the index
//    position match the chunks and index data records found, and the counts in the header.
// The payload of a message is not interpreted here (rosbag's deserialization bounds-checks it).
#pragma once

#include <cstdint>
#include <string>

namespace holdwatch::nodes::bag {

struct RosBagLayout {
  std::uint64_t file_bytes = 0;
  std::uint64_t index_pos = 0;
  std::uint32_t connections = 0;
  std::uint32_t chunks = 0;
  std::uint64_t messages = 0;  // index entries
};

// Throws BagError naming the file, the byte offset and the problem.
RosBagLayout checkRosBag(const std::string& path);

}  // namespace holdwatch::nodes::bag
