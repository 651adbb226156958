#pragma once
// A refused input: names the file, the line, the key and why. The command line exits with code 2.
#include <stdexcept>
#include <string>

namespace dem2d {

class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, long line, const std::string& key, const std::string& why)
      : std::runtime_error(format(file, line, key, why)), file_(file), line_(line), key_(key), why_(why) {}
  const std::string& file() const { return file_; }
  long line() const { return line_; }
  const std::string& key() const { return key_; }
  const std::string& why() const { return why_; }

 private:
  static std::string format(const std::string& file, long line, const std::string& key, const std::string& why) {
    std::string s = file;
    if (line > 0) s += ":" + std::to_string(line);
    s += ": ";
    if (!key.empty()) s += "key '" + key + "': ";
    return s + why;
  }
  std::string file_;
  long line_;
  std::string key_, why_;
};

}  // namespace dem2d
