#include <cstdio>

#include "app/commands.hpp"
#include "clusters/catalogue_report.hpp"

namespace dem2d {

int command_clusters(const std::vector<std::string>& args) {
  bool json = false;
  for (const auto& a : args) {
    if (a == "--json") json = true;
    else throw UsageError("clusters: unexpected argument '" + a + "'");
  }
  const std::string out = json ? clusters::catalogue_json() : clusters::catalogue_text();
  std::fputs(out.c_str(), stdout);
  return 0;
}

}  // namespace dem2d
