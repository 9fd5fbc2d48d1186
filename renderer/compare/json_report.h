// The machine-readable report of a comparison run (`versor compare --json`): the status and
// exit code, and per pair its frame, files, verdict, reasons, and per channel set every metric
// (and the statistical test's figures). Non-finite numbers (an infinite PSNR, an infinite
// error) are written as the strings "inf", "-inf" and "nan", since JSON has no such numbers.
#pragma once

#include <string>

#include "renderer/compare/comparison.h"

namespace versor {

/// The report as JSON text (two-space indented, ending in a newline).
std::string jsonReport(const CompareRun& run, const CompareOptions& options);

}  // namespace versor
