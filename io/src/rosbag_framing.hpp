// The ROS 1 bag format's framing, checked before rosbag_storage reads a bag:
// rosbag trusts every length and offset in the file, and corrupt ones crash
// it (see rosbag_log.cpp). Internal to aimbot_io.
#pragma once

#include <string>

namespace aimbot::io::detail {

// Bag v2.0 = "#ROSBAG V2.0\n" then records {u32 header_len, header, u32
// data_len, data}; a CONNECTION's data is a header too. A chunk record's
// "size" is its uncompressed size; the INDEX_DATA records after it hold
// `count` entries {u32 sec, u32 nsec, u32 offset into that chunk}. Checked,
// because rosbag trusts each and crashes otherwise:
//  - the first line is exactly that (rosbag sscanf's "#ROS%s V%d.%d" into a
//    100-byte buffer: "#ROSBA\x02 V2.0" passes as 2.0, a long one overflows);
//  - every header is a run of {u32 len, len bytes} fields ending at its end
//    (ros::Header::parse checks a len only against 1 MB and copies past it);
//  - index_pos and each CHUNK_INFO's chunk_pos are where a record (a CHUNK)
//    starts: elsewhere rosbag reads a length from inside a record, allocates
//    up to 4 GB for it and aborts on an assert when that fails;
//  - an uncompressed chunk's size is its data length (rosbag asserts it), its
//    records are framed and its index entries name MSG_DATA records in it;
//    a compressed chunk's entries at least lie inside it (its contents are
//    the codec's checksum's to vouch for).
// Throws InputError "FILE: corrupt or truncated bag: record at byte N: what"
// (or "FILE: cannot read ROS bag: not a ROS bag v2.0 ...") on any of these;
// returns quietly for a file it cannot open (rosbag reports that).
void check_framing(const std::string& path);

}  // namespace aimbot::io::detail
