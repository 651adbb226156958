#include "run/timeseries_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "run/crc32.hpp"
#include "io/input_error.hpp"

namespace dem2d {

TimeSeriesFile::~TimeSeriesFile() {
  if (f_) std::fclose(f_);
}

void TimeSeriesFile::fail(const char* what) {
  throw std::runtime_error(std::string("cannot ") + what + " " + path_ + ": " + std::strerror(errno));
}

void TimeSeriesFile::create(const std::string& path, const std::string& head) {
  path_ = path;
  f_ = std::fopen(path.c_str(), "wb");
  if (!f_) fail("write");
  bytes_ = 0;
  crc_ = 0;
  append(head);
}

void TimeSeriesFile::reopen(const std::string& path, std::uint64_t bytes, std::uint32_t crc) {
  path_ = path;
  f_ = std::fopen(path.c_str(), "r+b");
  if (!f_) throw InputError(path, 0, "", std::string("the checkpoint continues this time series, which cannot be opened: ") + std::strerror(errno));
  std::vector<char> buf(1 << 16);
  std::uint64_t done = 0;
  std::uint32_t c = 0;
  while (done < bytes) {
    const std::size_t want = static_cast<std::size_t>(std::min<std::uint64_t>(buf.size(), bytes - done));
    const std::size_t got = std::fread(buf.data(), 1, want, f_);
    if (got == 0) break;
    c = crc32_update(c, buf.data(), got);
    done += got;
  }
  if (done < bytes || c != crc)
    throw InputError(path, 0, "", "does not hold the rows the checkpoint recorded (" + std::to_string(bytes) + " bytes" +
                                      (done < bytes ? ", the file is shorter" : ", the contents differ") + "): cannot resume");
  if (std::fflush(f_) != 0 || ::ftruncate(fileno(f_), static_cast<off_t>(bytes)) != 0 || std::fseek(f_, 0, SEEK_END) != 0) fail("cut back");
  bytes_ = bytes;
  crc_ = crc;
}

void TimeSeriesFile::append(const std::string& text) {
  if (std::fwrite(text.data(), 1, text.size(), f_) != text.size()) fail("write");
  bytes_ += text.size();
  crc_ = crc32_update(crc_, text.data(), text.size());
}

void TimeSeriesFile::flush() {
  if (std::fflush(f_) != 0 || ::fsync(fileno(f_)) != 0) fail("write");
}

void TimeSeriesFile::close_at(std::uint64_t bytes) {
  if (std::fflush(f_) != 0) fail("write");
  if (bytes < bytes_ && ::ftruncate(fileno(f_), static_cast<off_t>(bytes)) != 0) fail("cut back");
  if (::fsync(fileno(f_)) != 0) fail("write");
  const int rc = std::fclose(f_);
  f_ = nullptr;
  if (rc != 0) fail("close");
}

}  // namespace dem2d
