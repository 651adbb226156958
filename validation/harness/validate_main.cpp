// dem2d-validate: runs validation cases and writes OUT/results.json (schema: docs/schemas/results.schema.json)
// and OUT/data/<case>/ for the figures.
//   dem2d-validate [--out DIR] [--case PREFIX ...] [--list]
// Exit code 0 if no check failed (a claim of the paper that "differs" is a finding, not a failure), 1 if
// any failed, 2 on bad arguments. Console: one line per case with its verdict counts, then one line per
// check that fails or differs, led by its verdict (the words of harness/verdict.hpp), then the totals.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "harness/validation_case.hpp"
#include "harness/validation_sections.hpp"
#include "harness/verdict.hpp"
#include "io/json.hpp"
#include "io/text_file.hpp"

using namespace dem2d;
using namespace dem2d::validation;

namespace {

std::string utc_now() {
  std::time_t t = std::time(nullptr);
  char b[32];
  std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return b;
}

void write_check(Json& j, const Check& c) {
  j.begin_object();
  j.field("id", c.id).field("section", c.section).field("case", c.case_id).field("kind", c.kind).field("title", c.title);
  std::isfinite(c.measured) ? j.field("measured", c.measured) : j.null_field("measured");
  std::isfinite(c.reference) ? j.field("reference", c.reference) : j.null_field("reference");
  j.field("unit", c.unit);
  std::isfinite(c.tolerance) ? j.field("tolerance", c.tolerance) : j.null_field("tolerance");
  j.field("tolerance_mode", c.tolerance_mode);
  std::isfinite(c.error) ? j.field("error", c.error) : j.null_field("error");
  j.field("pass", c.pass).field("verdict", c.verdict);
  j.field("reference_source", c.reference_source).field("tolerance_source", c.tolerance_source);
  if (!c.notes.empty()) j.field("notes", c.notes);
  j.end_object();
}

}  // namespace

int main(int argc, char** argv) {
  std::string out = std::string(DEM2D_SOURCE_DIR) + "/reports/latest";
  std::vector<std::string> wanted;
  bool list = false;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--out" && k + 1 < argc) out = argv[++k];
    else if (a == "--case" && k + 1 < argc) wanted.push_back(argv[++k]);
    else if (a == "--list") list = true;
    else {
      std::fprintf(stderr, "usage: dem2d-validate [--out DIR] [--case PREFIX ...] [--list]\n");
      return 2;
    }
  }
  auto selected = [&](const CaseInfo& c) {
    if (wanted.empty()) return true;
    for (const auto& w : wanted)
      if (c.id.compare(0, w.size(), w) == 0) return true;
    return false;
  };
  if (list) {
    for (const auto& c : registry()) std::printf("%s\t%s\n", c.id.c_str(), c.title.c_str());
    return 0;
  }
  std::vector<Check> checks;
  std::vector<Figure> figures;
  std::vector<std::pair<std::string, double>> timings;
  bool all_pass = true;
  int ran = 0;
  for (const auto& c : registry()) {
    if (!selected(c)) continue;
    ++ran;
    const std::string data = out + "/data/" + c.id;
    std::filesystem::create_directories(data);
    CaseContext ctx(c.id, c.section, data);
    const auto t0 = std::chrono::steady_clock::now();
    try {
      c.run(ctx);
    } catch (const std::exception& e) {
      ctx.absolute("ran", "the case ran to completion", 0, 1, 0, "-", "the case must run", "-").notes = e.what();
    }
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    timings.emplace_back(c.id, secs);
    std::vector<std::string> verdicts;
    for (const auto& k : ctx.checks) verdicts.push_back(k.verdict);
    const long fails = std::count(verdicts.begin(), verdicts.end(), verdict::fail);
    std::printf("%-40s %s  (%.1f s)\n", c.id.c_str(), verdict::counts_text(verdicts).c_str(), secs);
    for (const auto& k : ctx.checks)
      if (k.verdict == verdict::fail || k.verdict == verdict::differs)
        std::printf("   %s %s: measured %.6g, reference %.6g, tolerance %.3g (%s) %s\n", k.verdict.c_str(), k.id.c_str(), k.measured,
                    k.reference, k.tolerance, k.tolerance_mode.c_str(), k.notes.c_str());
    all_pass = all_pass && fails == 0;
    checks.insert(checks.end(), ctx.checks.begin(), ctx.checks.end());
    figures.insert(figures.end(), ctx.figures.begin(), ctx.figures.end());
  }
  if (ran == 0) {
    std::fprintf(stderr, "dem2d-validate: no case matches\n");
    return 2;
  }
  Json j;
  j.begin_object();
  j.field("title", "dem2d validation report").field("generated_utc", utc_now());
  j.begin_object("solver").field("version", "0.1").field("git", DEM2D_GIT_HASH).field("build", DEM2D_BUILD_TYPE).end_object();
  j.field("profile", "quick");
  j.begin_array("sections");
  for (const auto& s : report_sections()) j.begin_object().field("id", s.id).field("title", s.title).field("text", s.text).end_object();
  j.end_array();
  j.begin_array("checks");
  for (const auto& c : checks) write_check(j, c);
  j.end_array();
  j.begin_array("figures");
  for (const auto& f : figures) {
    j.begin_object().field("id", f.id).field("section", f.section).field("case", f.case_id).field("title", f.title);
    j.field("caption", f.caption).field("script", f.script).field("data", "data/" + f.case_id).end_object();
  }
  j.end_array();
  j.begin_array("provenance");
  for (const auto& t : timings)
    j.begin_object().field("case", t.first).field("wall_s", t.second).field("solver_git", DEM2D_GIT_HASH).end_object();
  j.end_array();
  j.end_object();
  write_file_atomic(out + "/results.json", j.str());
  std::vector<std::string> all;
  for (const auto& c : checks) all.push_back(c.verdict);
  const long failed = std::count(all.begin(), all.end(), verdict::fail);
  const std::string outcome = failed ? std::to_string(failed) + " failed" : "none failed";
  std::printf("%s; %s; results in %s/results.json\n", verdict::counts_text(all).c_str(), outcome.c_str(), out.c_str());
  return all_pass ? 0 : 1;
}
