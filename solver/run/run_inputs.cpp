#include "run/run_inputs.hpp"

#include <cstdio>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "run/crc32.hpp"

namespace dem2d {

namespace {
std::string hex8(std::uint32_t v) {
  char b[16];
  std::snprintf(b, sizeof b, "%08x", v);
  return b;
}
std::string describe(const InputHash& h) { return std::to_string(h.bytes) + " bytes, CRC-32 " + hex8(h.crc32); }
}  // namespace

std::vector<InputHash> hash_inputs(const std::vector<std::string>& paths) {
  std::vector<InputHash> out;
  for (const std::string& p : paths) {
    std::ifstream in(p, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read the input " + p + " to hash it");
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    out.push_back({p, bytes.size(), crc32(bytes)});
  }
  return out;
}

InputHash hash_overrides(const std::vector<std::string>& sets) {
  std::string name = "command line:", text;
  for (const std::string& a : sets) {
    name += " --set " + a;
    text += a + '\n';
  }
  return {name, text.size(), crc32(text)};
}

std::string inputs_changed(const std::vector<InputHash>& then, const std::vector<InputHash>& now) {
  for (std::size_t k = 0; k < now.size() || k < then.size(); ++k) {
    if (k >= then.size()) return "the run now also reads " + now[k].path;
    if (k >= now.size()) return "the run no longer reads " + then[k].path;
    if (!then[k].same_content(now[k])) return now[k].path + " changed (" + describe(then[k]) + ", now " + describe(now[k]) + ")";
  }
  return "";
}

std::string inputs_key(const std::vector<InputHash>& inputs) {
  std::uint32_t c = 0;
  for (const InputHash& h : inputs) {
    const std::string item = std::to_string(h.bytes) + '\n' + hex8(h.crc32) + '\n';
    c = crc32_update(c, item.data(), item.size());
  }
  return hex8(c);
}

}  // namespace dem2d
