#pragma once
// The one vocabulary of verdicts of every dem2d report (the same words as reports/vocabulary.py, which
// documents each; docs/schemas/results.schema.json enforces them):
//   a check               pass | fail | info            (a closed form, an independent computation, a bound)
//   a claim of the paper  reproduced | differs          (the paper's number; one deterministic computation)
// "differs" is a finding about the model, not a failure: dem2d-validate exits 1 on "fail" only.
#include <string>
#include <vector>

namespace dem2d::validation::verdict {

inline const std::string pass = "pass", fail = "fail", info = "info";
inline const std::string reproduced = "reproduced", differs = "differs";

inline const std::string& of_check(bool passed) { return passed ? pass : fail; }
inline const std::string& of_claim(bool met) { return met ? reproduced : differs; }

// the vocabulary's order (reports/vocabulary.py VERDICTS), for the counts a console line prints
inline const std::vector<std::string>& order() {
  static const std::vector<std::string> o = {pass, fail, info, reproduced, differs, "inconclusive", "not tested", "holds", "violated"};
  return o;
}

// "12 checks: 10 pass, 2 info; 3 claims of the paper: 1 reproduced, 2 differs" (reports/vocabulary.py counts_text)
std::string counts_text(const std::vector<std::string>& verdicts);

}  // namespace dem2d::validation::verdict
