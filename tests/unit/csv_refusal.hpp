#pragma once
// Shared check of the reference-data loaders: a bad row is refused with an error naming the file
// and the line (reference_data/*.csv; the loaders' "file:line: why" messages).
#include <cstdio>
#include <stdexcept>
#include <string>

#include <boost/test/unit_test.hpp>

namespace dem2d::test {

// Writes `content` to `path`, calls load(path) and checks that it throws std::runtime_error whose
// message contains "path:line:".
template <class Load>
void check_refusal_names_line(const std::string& path, const char* content, int line, Load load) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  BOOST_REQUIRE(f != nullptr);
  std::fputs(content, f);
  std::fclose(f);
  try {
    load(path);
    BOOST_FAIL("bad row accepted: " + path);
  } catch (const std::runtime_error& e) {
    BOOST_TEST(std::string(e.what()).find(path + ":" + std::to_string(line) + ":") != std::string::npos);
  }
}

}  // namespace dem2d::test
