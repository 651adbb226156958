#pragma once
// SIGINT / SIGTERM during a run: the handler only records the signal; the run loop looks at it every
// kSignalCheckSteps steps (and at output rows), writes a checkpoint and stops with exit code 128 + signal.
namespace dem2d {

constexpr long kSignalCheckSteps = 256;

class StopSignals {
 public:
  StopSignals();   // installs the handlers
  ~StopSignals();  // restores the default handlers
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  int pending() const;  // the signal received, or 0
};

}  // namespace dem2d
