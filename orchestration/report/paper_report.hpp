#pragma once
// docs/paper-reproduction.md: the paper's obstacles, the experiments, the scheme variants on
// them, error against run time and where this project differs from the paper.
#include <filesystem>
#include <string>

#include "orchestration/report/variant_runs.hpp"

namespace dambreak::orchestration {

// The report's markdown; its pictures are written into `figures` (linked as figures/NAME).
std::string paper_report(bool quick, const std::filesystem::path& figures, VariantRuns& runs);

}  // namespace dambreak::orchestration
