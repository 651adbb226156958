#include "run/checkpoint_file.hpp"

#include <cstring>

#include "io/binary_stream.hpp"
#include "run/crc32.hpp"
#include "io/input_error.hpp"

namespace dem2d {

namespace {
constexpr char kMagic[8] = {'D', 'E', 'M', '2', 'R', 'U', 'N', '3'};
constexpr std::size_t kHeader = 8 + 8 + 4;
}  // namespace

std::string encode_checkpoint(const Checkpoint& c) {
  BinaryWriter w;
  w.put(static_cast<std::uint64_t>(c.inputs.size()));
  for (const InputHash& h : c.inputs) {
    w.put(h.path);
    w.put(h.bytes);
    w.put(h.crc32);
  }
  const RunProgress& p = c.progress;
  w.put(p.step);
  w.put(p.series_bytes);
  w.put(p.series_crc);
  w.put(p.next_state);
  w.put(static_cast<std::uint64_t>(p.written.size()));
  for (const std::string& f : p.written) w.put(f);
  w.put(c.simulation);
  const std::string& payload = w.bytes();
  std::string out(kMagic, sizeof kMagic);
  const std::uint64_t n = payload.size();
  const std::uint32_t crc = crc32(payload);
  out.append(reinterpret_cast<const char*>(&n), sizeof n);
  out.append(reinterpret_cast<const char*>(&crc), sizeof crc);
  return out + payload;
}

Checkpoint decode_checkpoint(const std::string& bytes, const std::string& path) {
  auto refuse = [&](const std::string& why) {
    return InputError(path, 0, "", why + ": cannot resume from it (start again with --overwrite)");
  };
  if (bytes.size() < kHeader || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    throw refuse("not a checkpoint of this dem2d version");
  std::uint64_t n = 0;
  std::uint32_t crc = 0;
  std::memcpy(&n, bytes.data() + 8, sizeof n);
  std::memcpy(&crc, bytes.data() + 16, sizeof crc);
  if (n != bytes.size() - kHeader) throw refuse("the checkpoint is truncated or has trailing bytes");
  const std::string payload = bytes.substr(kHeader);
  if (crc32(payload) != crc) throw refuse("the checkpoint is corrupted (its CRC-32 does not match its contents)");
  Checkpoint c;
  try {
    BinaryReader r(payload);
    std::uint64_t count = 0;
    r.get(count);
    if (count > payload.size()) throw std::runtime_error("bad input count");
    c.inputs.resize(count);
    for (InputHash& h : c.inputs) {
      r.get(h.path);
      r.get(h.bytes);
      r.get(h.crc32);
    }
    RunProgress& p = c.progress;
    r.get(p.step);
    r.get(p.series_bytes);
    r.get(p.series_crc);
    r.get(p.next_state);
    r.get(count);
    if (count > payload.size()) throw std::runtime_error("bad file count");
    p.written.resize(count);
    for (std::string& f : p.written) r.get(f);
    r.get(c.simulation);
    if (!r.done()) throw std::runtime_error("trailing bytes");
  } catch (const std::runtime_error& e) {
    throw refuse(std::string("the checkpoint's contents are inconsistent (") + e.what() + ")");
  }
  return c;
}

}  // namespace dem2d
