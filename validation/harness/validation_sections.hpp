#pragma once
// The report's sections, in order, with the text that introduces each.
#include <string>
#include <vector>

namespace dem2d::validation {
struct Section {
  std::string id, title, text;
};
const std::vector<Section>& report_sections();
}  // namespace dem2d::validation
