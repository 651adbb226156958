#pragma once
// A minimal JSON writer (objects, arrays, numbers with 17 significant digits, escaped strings).
#include <string>
#include <vector>

namespace dem2d {

class Json {
 public:
  Json& begin_object(const std::string& key = "");
  Json& end_object();
  Json& begin_array(const std::string& key = "");
  Json& end_array();
  Json& field(const std::string& key, double v);
  Json& field(const std::string& key, long long v);
  Json& field(const std::string& key, int v) { return field(key, static_cast<long long>(v)); }
  Json& field(const std::string& key, long v) { return field(key, static_cast<long long>(v)); }
  Json& field(const std::string& key, std::size_t v) { return field(key, static_cast<long long>(v)); }
  Json& field(const std::string& key, bool v);
  Json& field(const std::string& key, const std::string& v);
  Json& field(const std::string& key, const char* v) { return field(key, std::string(v)); }
  Json& null_field(const std::string& key);
  const std::string& str() const { return out_; }
  static std::string quote(const std::string& s);
  static std::string number(double v);

 private:
  void prefix(const std::string& key);
  std::string out_;
  std::vector<bool> first_;
};

}  // namespace dem2d
