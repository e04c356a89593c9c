// The batch's tables: summary.csv and summary.json (one row per case, with what became
// of it), and inventory.csv (--list-only: the cases and what would be done), each
// written under a temporary name and renamed, so a reader never sees half a table.
#pragma once

#include <string>
#include <vector>

#include "BatchCases.h"
#include "CaseResult.h"

namespace dsc::batch {

void writeSummary(const std::string& outputDir, const std::vector<BatchCase>& cases,
                  const std::vector<CaseResult>& results);
void writeInventory(const std::string& outputDir, const std::vector<BatchCase>& cases);

}  // namespace dsc::batch
