#pragma once
// Reading input text files safely, and writing output files atomically.
#include <string>

namespace dem2d {

// Reads a whole file; refuses (InputError) a missing file, one above max_bytes, one with a NUL byte
// or invalid UTF-8, naming the file and the line of the first bad byte.
std::string read_text_file(const std::string& path, std::size_t max_bytes);

// Writes `content` to `path` atomically: a temporary file in the same folder, flushed (fsync) and
// renamed over the target, so a reader never sees a half-written file. Throws std::runtime_error.
void write_file_atomic(const std::string& path, const std::string& content);

}  // namespace dem2d
