// The reports the array tasks of a farm job left under reports/: one batch report
// (renderer/batch/batch_report.h) per task attempt, read back into BatchReport so that the
// farm's status and merged report are computed from what each worker wrote, not from memory.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "renderer/batch/batch_report.h"
#include "renderer/core/error.h"

namespace versor {

/// A batch report that is not one; what() names the file and the field.
class ReportFormatError : public Error {
public:
    using Error::Error;
};

/// One run of one array task, as its report tells it.
struct TaskAttempt {
    /// The report's file name without ".json": "<array job id>_<task id>", for messages.
    std::string name;
    std::filesystem::path path;
    BatchReport report;
};

/// Parses a batch report's JSON (the form BatchReport::toJson() writes). Throws
/// ReportFormatError `<origin>: <field>: expected ..., found ...` for anything else.
BatchReport parseBatchReport(const nlohmann::json& json, const std::string& origin);

/// Reads and parses the report at `path`. Throws IoError when it cannot be read and
/// ReportFormatError when it is not valid JSON or not a batch report (naming the file).
BatchReport readBatchReport(const std::filesystem::path& path);

/// Every report (*.json) in `reportsDir`, oldest attempt first (by the worker's start time, then
/// by name); none when the folder does not exist. Throws as readBatchReport() does.
std::vector<TaskAttempt> readTaskAttempts(const std::filesystem::path& reportsDir);

}  // namespace versor
