// Writing outputs so that a reader sees either the old file or the new one,
// never half of it (write PATH.tmp in the same folder, then rename), and so
// that a bad output path or a full disk is a one-line InputError naming the
// path, never an internal error or "wrote" over an empty file.
#pragma once

#include <string>

namespace aimbot::io {

// Throws InputError naming `path` when the file cannot be written, flushed
// (a full disk) or renamed; the temporary file is removed in every case.
void write_file_atomic(const std::string& path, const std::string& bytes);

// Creates the output folder `dir` (and its parents) unless it exists.
// Throws InputError "FLAG DIR: reason" for an empty name, a path that names
// an existing file or goes below one, a symlink loop, an over-long name or a
// folder that cannot be created or written. `flag` names where the path came
// from (e.g. "--out").
void make_output_dir(const std::string& dir, const std::string& flag = "--out");

}  // namespace aimbot::io
