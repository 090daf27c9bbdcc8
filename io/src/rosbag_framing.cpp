// The framing check before rosbag_storage opens a bag (rosbag_framing.hpp).
#include "rosbag_framing.hpp"

#include <rosbag/constants.h>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <string_view>
#include <utility>
#include <vector>

#include "aimbot/hal/error.hpp"

namespace aimbot::io::detail {
namespace {

std::uint32_t u32_le(const unsigned char* b) {
  return static_cast<std::uint32_t>(b[0]) | static_cast<std::uint32_t>(b[1]) << 8 |
         static_cast<std::uint32_t>(b[2]) << 16 | static_cast<std::uint32_t>(b[3]) << 24;
}

std::uint32_t read_u32(std::ifstream& in, const std::string& path, std::uint64_t record_at) {
  unsigned char b[4];
  if (!in.read(reinterpret_cast<char*>(b), 4))
    throw input_error(path, "", "truncated bag: record at byte " + std::to_string(record_at) + " is cut off");
  return u32_le(b);
}

// Value of field `name` in a record header ({u32 len, "name=value"}...);
// empty if absent. Not ros::Header::parse: that one logs to stderr.
std::string header_field(std::string_view header, const std::string& name) {
  std::size_t i = 0;
  while (i + 4 <= header.size()) {
    const std::uint32_t len = u32_le(reinterpret_cast<const unsigned char*>(header.data() + i));
    if (len > header.size() - i - 4) break;
    const std::string_view f(header.data() + i + 4, len);
    if (f.size() > name.size() && f.substr(0, name.size()) == name && f[name.size()] == '=')
      return std::string(f.substr(name.size() + 1));
    i += 4 + len;
  }
  return {};
}

// True when `h` is a run of fields {u32 len, len bytes} ending exactly at its
// end. ros::Header::parse needs that and checks each len only against 1 MB,
// copying past the buffer otherwise (heap overflow found by libFuzzer).
bool fields_framed(std::string_view h) {
  std::size_t i = 0;
  while (i < h.size()) {
    if (h.size() - i < 4) return false;
    const std::uint32_t len = u32_le(reinterpret_cast<const unsigned char*>(h.data() + i));
    if (len > h.size() - i - 4) return false;
    i += 4 + len;
  }
  return true;
}

int op_of(std::string_view header) {
  const std::string op = header_field(header, rosbag::OP_FIELD_NAME);
  return op.size() == 1 ? static_cast<unsigned char>(op[0]) : -1;
}

using Records = std::vector<std::pair<std::uint64_t, int>>;  // (position, op), increasing

// The op of the record starting at `at`; -2 when none starts there.
int op_at(const Records& records, std::uint64_t at) {
  const auto it = std::lower_bound(records.begin(), records.end(), std::make_pair(at, -2));
  return it != records.end() && it->first == at ? it->second : -2;
}

// The records of an uncompressed chunk, framed like the file's: rosbag reads
// them from its buffer trusting every length.
template <class Corrupt>
Records chunk_records(std::string_view c, Corrupt&& corrupt) {
  Records out;
  for (std::size_t at = 0; at < c.size();) {
    const std::string where = "its record at offset " + std::to_string(at);
    if (c.size() - at < 8) throw corrupt(where + " is cut off");
    const std::uint32_t header_len = u32_le(reinterpret_cast<const unsigned char*>(c.data() + at));
    if (header_len > c.size() - at - 8) throw corrupt(where + ": header overruns the chunk");
    const std::string_view header = c.substr(at + 4, header_len);
    const std::uint32_t data_len = u32_le(reinterpret_cast<const unsigned char*>(c.data() + at + 4 + header_len));
    if (data_len > c.size() - at - 8 - header_len) throw corrupt(where + ": data overruns the chunk");
    const int op = op_of(header);
    const bool connection = op == rosbag::OP_CONNECTION;
    if (!fields_framed(header) || (connection && !fields_framed(c.substr(at + 8 + header_len, data_len))))
      throw corrupt(where + ": a header field overruns its header");
    out.emplace_back(at, op);
    at += 8 + std::size_t{header_len} + data_len;
  }
  return out;
}

}  // namespace

void check_framing(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return;  // rosbag reports it
  const std::uint64_t file_size = static_cast<std::uint64_t>(in.tellg());
  in.seekg(0);
  const std::string magic = "#ROSBAG V" + rosbag::VERSION + "\n";
  std::string first(magic.size(), '\0');
  if (!in.read(first.data(), static_cast<std::streamsize>(first.size())) || first != magic)
    throw input_error(path, "", "cannot read ROS bag: not a ROS bag v" + rosbag::VERSION + " (its first line is not " +
                                    magic.substr(0, magic.size() - 1) + ")");
  const auto corrupt_at = [&](std::uint64_t at, const std::string& what) {
    return input_error(path, "", "corrupt or truncated bag: record at byte " + std::to_string(at) + ": " + what);
  };
  std::uint64_t pos = magic.size();
  const auto corrupt = [&](const std::string& what) { return corrupt_at(pos, what); };
  Records records, chunk;  // the file's; the last chunk's (when uncompressed)
  bool chunk_inspected = false;
  std::uint64_t chunk_size = 0, index_pos = 0;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> chunk_infos;  // (record position, chunk_pos)
  std::string header, data;
  for (; pos < file_size; in.seekg(static_cast<std::streamoff>(pos))) {
    const std::uint32_t header_len = read_u32(in, path, pos);
    if (header_len > file_size - pos - 4) throw corrupt("header overruns the file");
    header.resize(header_len);
    in.read(header.data(), header_len);
    const std::uint32_t data_len = read_u32(in, path, pos);
    const std::uint64_t data_at = pos + 8 + header_len;
    if (data_at > file_size || data_len > file_size - data_at) throw corrupt("data overruns the file");
    const int op = op_of(header);
    const auto u32_field = [&](const std::string& name) {
      const std::string v = header_field(header, name);
      return v.size() == 4 ? u32_le(reinterpret_cast<const unsigned char*>(v.data())) : 0u;
    };
    const auto u64_field = [&](const std::string& name) {
      const std::string v = header_field(header, name);
      const auto* b = reinterpret_cast<const unsigned char*>(v.data());
      return v.size() == 8 ? u32_le(b) | std::uint64_t{u32_le(b + 4)} << 32 : 0u;
    };
    const bool uncompressed_chunk =
        op == rosbag::OP_CHUNK && header_field(header, rosbag::COMPRESSION_FIELD_NAME) == rosbag::COMPRESSION_NONE;
    if (op == rosbag::OP_CONNECTION || uncompressed_chunk) {
      data.resize(data_len);
      in.read(data.data(), data_len);
    }
    if (!fields_framed(header) || (op == rosbag::OP_CONNECTION && !fields_framed(data)))
      throw corrupt("a header field overruns its header");
    records.emplace_back(pos, op);
    if (op == rosbag::OP_FILE_HEADER) index_pos = u64_field(rosbag::INDEX_POS_FIELD_NAME);
    if (op == rosbag::OP_CHUNK_INFO) chunk_infos.emplace_back(pos, u64_field(rosbag::CHUNK_POS_FIELD_NAME));
    if (op == rosbag::OP_CHUNK) {
      chunk_size = u32_field(rosbag::SIZE_FIELD_NAME);
      chunk_inspected = uncompressed_chunk;
      if (uncompressed_chunk && chunk_size != data_len)
        throw corrupt("uncompressed chunk of size " + std::to_string(chunk_size) + " holds " + std::to_string(data_len) +
                      " bytes");
      if (uncompressed_chunk) chunk = chunk_records(data, [&](const std::string& w) { return corrupt("chunk: " + w); });
    } else if (op == rosbag::OP_INDEX_DATA) {
      const std::uint32_t count = u32_field(rosbag::COUNT_FIELD_NAME);
      if (static_cast<std::uint64_t>(count) * 12 != data_len)
        throw corrupt("index of " + std::to_string(count) + " entries in " + std::to_string(data_len) + " bytes");
      for (std::uint32_t i = 0; i < count; ++i) {
        read_u32(in, path, pos);  // sec
        read_u32(in, path, pos);  // nsec
        const std::uint32_t offset = read_u32(in, path, pos);
        // A message record needs at least its two length fields inside the chunk.
        if (static_cast<std::uint64_t>(offset) + 8 > chunk_size ||
            (chunk_inspected && op_at(chunk, offset) != rosbag::OP_MSG_DATA))
          throw corrupt("index points to offset " + std::to_string(offset) + " of a " + std::to_string(chunk_size) +
                        "-byte chunk, where no message starts");
      }
    }
    pos = data_at + data_len;
  }
  // 0 means "not indexed", which rosbag reports itself.
  if (index_pos != 0 && op_at(records, index_pos) == -2)
    throw corrupt_at(magic.size(), "index_pos " + std::to_string(index_pos) + " is not where a record starts");
  for (const auto& [at, chunk_pos] : chunk_infos)
    if (op_at(records, chunk_pos) != rosbag::OP_CHUNK)
      throw corrupt_at(at, "chunk_pos " + std::to_string(chunk_pos) + " is not where a chunk starts");
}

}  // namespace aimbot::io::detail
