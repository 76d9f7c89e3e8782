// The batch summary that `kestrel batch` writes: one row per flight, with the swept parameters, the
// flight's status and the values it reached (schemas/report.md, "Batch summaries").
//
// Columns in order: index, script, parameters..., status, steps, "time [s]", values... ("end NAME
// [UNIT]", "min ...", "max ..."), compare, detail. Parameters are the columns between script and
// status, values those between "time [s]" and compare.
#pragma once

#include "report/rfc4180.h"

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace kestrel {

struct BatchFlight {
    std::size_t line = 0;            // where its record starts in the file
    std::size_t index = 0;
    std::string script;
    std::vector<double> parameters;  // one per BatchSummary::parameters
    std::string status;              // ok, load_error, non_finite, ...
    std::vector<double> values;      // one per BatchSummary::values; NaN where the field is empty
                                     // (parameters are always finite numbers)
    std::string compare;             // pass, fail or empty
    std::string detail;
    std::vector<std::string> fields; // the record as read, for the summary table
};

struct BatchSummary {
    std::string path;
    std::vector<std::string> header;
    std::vector<std::string> parameters;  // their headers, "NAME [UNIT]" or "NAME"
    std::vector<std::string> values;      // their headers, "end NAME [UNIT]", ...
    std::vector<BatchFlight> flights;
};

// The statuses a flight can have, and whether one counts as a flight that went well.
bool is_batch_status(std::string_view status);
inline bool flight_ok(const BatchFlight& f) { return f.status == "ok"; }

// A header that is a batch summary's: its first field is "index" and it has "status" and "detail".
bool is_batch_summary_header(const std::vector<std::string>& header);

// Reads a summary already split into records (rfc4180.h). Throws std::runtime_error
// "PATH:LINE: error: ..." for a missing or misplaced column, a ragged record, a status that is not
// one of the known ones, or a parameter, value or index that is not a number.
BatchSummary parse_batch_summary(const TextCsv& csv);

} // namespace kestrel
