#pragma once
// A validation case: runs scenes, computes metrics, and records checks (measured vs reference with a
// tolerance, each with the source of the reference and of the tolerance) and figures for the report.
// Cases register themselves with DEM2D_VALIDATION_CASE; `dem2d-validate` runs any subset.
#include <functional>
#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace dem2d::validation {

struct Check {
  std::string id, section, case_id, kind, title, unit;
  double measured = 0, reference = 0, tolerance = 0, error = 0;
  std::string tolerance_mode;  // relative | absolute | at_most | at_least | info
  bool pass = false;
  std::string verdict;         // pass | fail | info, or reproduced | differs (harness/verdict.hpp)
  std::string reference_source, tolerance_source, notes;
};

struct Figure {
  std::string id, section, case_id, title, caption, script;  // script: relative to the repo root
};

class CaseContext {
 public:
  CaseContext(std::string case_id, std::string section, std::string data_dir)
      : case_id_(std::move(case_id)), section_(std::move(section)), data_dir_(std::move(data_dir)) {}

  // |measured - reference| / |reference| <= tolerance
  Check& relative(const std::string& id, const std::string& title, double measured, double reference, double tolerance,
                  const std::string& unit, const std::string& reference_source, const std::string& tolerance_source);
  // |measured - reference| <= tolerance
  Check& absolute(const std::string& id, const std::string& title, double measured, double reference, double tolerance,
                  const std::string& unit, const std::string& reference_source, const std::string& tolerance_source);
  // measured <= bound (at_most) or measured >= bound (at_least)
  Check& bound(const std::string& id, const std::string& title, double measured, double bound, bool at_most,
               const std::string& unit, const std::string& reference_source, const std::string& tolerance_source);
  // a recorded value without a verdict
  Check& info(const std::string& id, const std::string& title, double measured, const std::string& unit, const std::string& notes);

  void figure(const std::string& id, const std::string& title, const std::string& caption, const std::string& script);
  // Writes data_dir/name (CSV with a '# ' header line), for figures.
  void write_csv(const std::string& name, const std::string& header, const std::vector<std::vector<double>>& rows) const;

  const std::string& data_dir() const { return data_dir_; }
  const std::string& case_id() const { return case_id_; }
  std::vector<Check> checks;
  std::vector<Figure> figures;
  std::string kind = "analytic";

 private:
  Check& add(Check c);
  // error <= tolerance, with the error already computed in the given mode
  Check& within(const std::string& id, const std::string& title, double measured, double reference, double tolerance,
                const std::string& unit, const std::string& rs, const std::string& ts, const char* mode, double error);
  std::string case_id_, section_, data_dir_;
};

struct CaseInfo {
  std::string id, section, title;
  std::function<void(CaseContext&)> run;
};

std::vector<CaseInfo>& registry();
struct Registrar {
  Registrar(const char* id, const char* section, const char* title, void (*fn)(CaseContext&)) {
    registry().push_back({id, section, title, fn});
  }
};

#define DEM2D_VALIDATION_CASE(ID, SECTION, TITLE, FN) \
  static const ::dem2d::validation::Registrar dem2d_registrar_##FN(ID, SECTION, TITLE, FN)

// A scene from validation/<relative path>, checked by the loader like any user scene.
Scene load_validation_scene(const std::string& relative_path);
// Sets an explicit step (s) and re-derives the step count; refuses a step above dt_crit unless allowed.
void set_time_step(Scene& s, double dt, bool allow_unstable = false);
void set_duration(Scene& s, double duration);

}  // namespace dem2d::validation
