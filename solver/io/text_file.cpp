#include "io/text_file.hpp"

#include <fcntl.h>
#include <filesystem>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "io/input_error.hpp"

namespace dem2d {

namespace {
// Index of the first byte that breaks UTF-8, or npos.
std::size_t first_invalid_utf8(const std::string& s) {
  std::size_t i = 0;
  const std::size_t n = s.size();
  while (i < n) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    int len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    if (len == 0 || (c == 0xC0 || c == 0xC1) || i + static_cast<std::size_t>(len) > n) return i;
    for (int k = 1; k < len; ++k)
      if ((static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]) >> 6) != 0x2) return i;
    i += static_cast<std::size_t>(len);
  }
  return std::string::npos;
}
long line_of(const std::string& s, std::size_t pos) {
  long line = 1;
  for (std::size_t i = 0; i < pos && i < s.size(); ++i) line += s[i] == '\n';
  return line;
}
}  // namespace

std::string read_text_file(const std::string& path, std::size_t max_bytes) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, 0, "", "is a folder, not a file");
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw InputError(path, 0, "", std::string("cannot open the file: ") + std::strerror(errno));
  const auto size = static_cast<std::size_t>(in.tellg());
  if (size > max_bytes)
    throw InputError(path, 0, "", "the file is " + std::to_string(size) + " bytes; the limit for this kind of file is " +
                                      std::to_string(max_bytes) + " bytes");
  in.seekg(0);
  std::string s(size, '\0');
  in.read(s.data(), static_cast<std::streamsize>(size));
  if (!in) throw InputError(path, 0, "", "could not read the whole file");
  const std::size_t nul = s.find('\0');
  if (nul != std::string::npos) throw InputError(path, line_of(s, nul), "", "the file contains a NUL byte: not a text file");
  const std::size_t bad = first_invalid_utf8(s);
  if (bad != std::string::npos) throw InputError(path, line_of(s, bad), "", "the file is not valid UTF-8 text");
  return s;
}

void write_file_atomic(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw std::runtime_error("cannot write " + tmp + ": " + std::strerror(errno));
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t w = ::write(fd, content.data() + done, content.size() - done);
    if (w < 0) {
      if (errno == EINTR) continue;
      const std::string why = std::strerror(errno);
      ::close(fd);
      ::unlink(tmp.c_str());
      throw std::runtime_error("cannot write " + tmp + ": " + why);
    }
    done += static_cast<std::size_t>(w);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw std::runtime_error("cannot flush " + tmp + ": " + why);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw std::runtime_error("cannot rename " + tmp + " to " + path + ": " + why);
  }
}

}  // namespace dem2d
