// The dissertation's claims in the report (claims.h computes them): a summary section, and the
// claims page with one section a claim.
#pragma once

#include <filesystem>
#include <vector>

#include "app/claims.h"
#include "app/report_document.h"

namespace grove::app {

Section ClaimsSummary(const std::vector<ClaimResult>& claims, const std::filesystem::path& yaml);
std::vector<Section> ClaimsPage(const std::vector<ClaimResult>& claims, const std::filesystem::path& yaml);

}  // namespace grove::app
