#pragma once
// Named time-step presets: `[time] preset = "<name>"` instead of `dt_fraction` (docs/scene_reference.md).
//
// A preset bundles the numerical knobs only, here the step as a fraction of dt_crit. The shear
// velocity and a mass scaling change the physics of the test (its inertial number), so a scene
// states them itself. The values are DERIVED from the trade study's paired seed ensembles
// (make trade-study: validation/trade/trade_presets.py, which fails a check when this table
// disagrees), measured on the quick C5A dense shear cases, 10 seeds per step (reports/latest/trade/
// ensembles.csv; the figures below from the campaign of 2026-12-15, 410 runs, 1.52 CPU-hours measured):
#include <array>
#include <string>

namespace dem2d {

struct StepPreset {
  const char* name;
  double dt_fraction;
};

inline constexpr std::array<StepPreset, 3> kStepPresets{{
    // the largest step free in every macroscopic measure (peak, steady, profile, dilation under
    // constant stress; peak, steady, profile, normal force, B under constant volume with damage): no
    // bias shown by the pairs, the trend over the steps within +-0.5 seed spread; 0.3 is not (the
    // dilation's trend interval is wider). Its energy-audit residual under constant volume, 1.25e-3 of
    // the input, is above the shear campaigns' 1e-3: fast trades the audit's precision
    {"fast", 0.2},
    // the largest free step whose energy audit also stays within 1e-3 in both families (constant
    // volume: 5.2e-4, upper 95 % bound 7.4e-4): the step the shear campaigns run at
    {"balanced", 0.1},
    // the smallest step of the study, the one the others are measured against
    {"reference", 0.02},
}};

}  // namespace dem2d
