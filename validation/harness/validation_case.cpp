#include "harness/validation_case.hpp"

#include <cmath>
#include <cstdio>

#include "harness/verdict.hpp"
#include "io/text_file.hpp"
#include "scene/scene_checks.hpp"

namespace dem2d::validation {

std::vector<CaseInfo>& registry() {
  static std::vector<CaseInfo> cases;
  return cases;
}

Check& CaseContext::add(Check c) {
  c.case_id = case_id_;
  c.section = section_;
  if (c.kind.empty()) c.kind = kind;
  c.id = case_id_ + "." + c.id;
  if (c.verdict.empty()) c.verdict = verdict::of_check(c.pass);
  checks.push_back(std::move(c));
  return checks.back();
}

Check& CaseContext::within(const std::string& id, const std::string& title, double measured, double reference, double tolerance,
                           const std::string& unit, const std::string& rs, const std::string& ts, const char* mode, double error) {
  Check c;
  c.id = id; c.title = title; c.measured = measured; c.reference = reference; c.tolerance = tolerance; c.unit = unit;
  c.tolerance_mode = mode;
  c.error = error;
  c.pass = std::isfinite(c.error) && c.error <= tolerance;
  c.reference_source = rs; c.tolerance_source = ts;
  return add(c);
}

Check& CaseContext::relative(const std::string& id, const std::string& title, double measured, double reference, double tolerance,
                             const std::string& unit, const std::string& rs, const std::string& ts) {
  return within(id, title, measured, reference, tolerance, unit, rs, ts, "relative", std::fabs(measured - reference) / std::fabs(reference));
}

Check& CaseContext::absolute(const std::string& id, const std::string& title, double measured, double reference, double tolerance,
                             const std::string& unit, const std::string& rs, const std::string& ts) {
  return within(id, title, measured, reference, tolerance, unit, rs, ts, "absolute", std::fabs(measured - reference));
}

Check& CaseContext::bound(const std::string& id, const std::string& title, double measured, double bound, bool at_most,
                          const std::string& unit, const std::string& rs, const std::string& ts) {
  Check c;
  c.id = id; c.title = title; c.measured = measured; c.reference = bound; c.tolerance = bound; c.unit = unit;
  c.tolerance_mode = at_most ? "at_most" : "at_least";
  c.error = measured - bound;
  c.pass = std::isfinite(measured) && (at_most ? measured <= bound : measured >= bound);
  c.reference_source = rs; c.tolerance_source = ts;
  return add(c);
}

Check& CaseContext::info(const std::string& id, const std::string& title, double measured, const std::string& unit, const std::string& notes) {
  Check c;
  c.id = id; c.title = title; c.measured = measured; c.reference = NAN; c.tolerance = NAN; c.unit = unit;
  c.tolerance_mode = "info";
  c.error = NAN;
  c.pass = true;
  c.verdict = verdict::info;
  c.reference_source = "-"; c.tolerance_source = "-"; c.notes = notes;
  return add(c);
}

void CaseContext::figure(const std::string& id, const std::string& title, const std::string& caption, const std::string& script) {
  figures.push_back({case_id_ + "." + id, section_, case_id_, title, caption, script});
}

void CaseContext::write_csv(const std::string& name, const std::string& header, const std::vector<std::vector<double>>& rows) const {
  std::string out = "# " + header + "\n";
  char b[64];
  for (const auto& r : rows) {
    for (std::size_t k = 0; k < r.size(); ++k) {
      std::snprintf(b, sizeof b, "%s%.10g", k ? "," : "", r[k]);
      out += b;
    }
    out += "\n";
  }
  write_file_atomic(data_dir_ + "/" + name, out);
}

Scene load_validation_scene(const std::string& relative_path) {
  return load_scene(std::string(DEM2D_SOURCE_DIR) + "/validation/" + relative_path);
}

void set_time_step(Scene& s, double dt, bool allow_unstable) {
  s.dt_fraction = 0;
  s.dt_given = dt;
  s.allow_unstable_dt = allow_unstable;
  s.output_interval = 0;
  derive_time_step(s, 0);
}

void set_duration(Scene& s, double duration) {
  s.duration = duration;
  s.output_interval = 0;
  derive_time_step(s, 0);
}

}  // namespace dem2d::validation
