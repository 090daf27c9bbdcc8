// Writing a whole file so that a reader sees either the old file or the new
// one, never half of it: write PATH.tmp in the same folder, then rename.
#pragma once

#include <string>

namespace aimbot::io {

// Throws InputError naming `path` when the file cannot be written or renamed.
void write_file_atomic(const std::string& path, const std::string& bytes);

}  // namespace aimbot::io
