#include "harness/verdict.hpp"

#include <algorithm>

namespace dem2d::validation::verdict {

std::string counts_text(const std::vector<std::string>& verdicts) {
  struct Family {
    const char *one, *many;
    std::vector<std::string> words;
  };
  const Family families[] = {{"check", "checks", {pass, fail, info}},
                             {"claim of the paper", "claims of the paper", {reproduced, differs, "inconclusive", "not tested"}},
                             {"invariant", "invariants", {"holds", "violated"}}};
  std::string out;
  for (const auto& f : families) {
    std::string parts;
    long total = 0;
    for (const auto& w : f.words) {
      const long n = std::count(verdicts.begin(), verdicts.end(), w);
      if (n == 0) continue;
      total += n;
      parts += (parts.empty() ? "" : ", ") + std::to_string(n) + " " + w;
    }
    if (total == 0) continue;
    out += (out.empty() ? "" : "; ") + std::to_string(total) + " " + (total == 1 ? f.one : f.many) + ": " + parts;
  }
  return out.empty() ? "no verdicts" : out;
}

}  // namespace dem2d::validation::verdict
