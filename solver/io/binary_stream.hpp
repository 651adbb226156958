#pragma once
// Byte-exact serialisation of numbers and arrays for checkpoints (the machine's native layout:
// a checkpoint is for resuming on the same build, not for exchange).
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace dem2d {

class BinaryWriter {
 public:
  template <class T> void put(const T& v) { out_.append(reinterpret_cast<const char*>(&v), sizeof(T)); }
  template <class T> void put(const std::vector<T>& v) {
    put(static_cast<std::uint64_t>(v.size()));
    if (!v.empty()) out_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void put(const std::string& s) {
    put(static_cast<std::uint64_t>(s.size()));
    out_ += s;
  }
  // One spelling for writing and reading (see BinaryReader::io): serialise(archive) functions.
  template <class T> void io(const T& v) { put(v); }
  const std::string& bytes() const { return out_; }

 private:
  std::string out_;
};

class BinaryReader {
 public:
  explicit BinaryReader(const std::string& bytes) : in_(bytes) {}
  template <class T> void get(T& v) { take(&v, sizeof(T)); }
  template <class T> void get(std::vector<T>& v) {
    std::uint64_t n = 0;
    get(n);
    if (n > (in_.size() - pos_) / (sizeof(T) ? sizeof(T) : 1)) throw std::runtime_error("checkpoint truncated");
    v.resize(n);
    if (n) take(v.data(), n * sizeof(T));
  }
  void get(std::string& s) {
    std::uint64_t n = 0;
    get(n);
    if (n > in_.size() - pos_) throw std::runtime_error("checkpoint truncated");
    s.assign(in_, pos_, n);
    pos_ += n;
  }
  template <class T> void io(T& v) { get(v); }
  bool done() const { return pos_ == in_.size(); }

 private:
  void take(void* p, std::size_t n) {
    if (n > in_.size() - pos_) throw std::runtime_error("checkpoint truncated");
    std::memcpy(p, in_.data() + pos_, n);
    pos_ += n;
  }
  const std::string& in_;
  std::size_t pos_ = 0;
};

}  // namespace dem2d
