#pragma once
// A case's entry in results.json: Google Benchmark's "aggregate" entry
// `<id>_median`, carrying every field of CaseResult through one table.
#include <string>

#include <nlohmann/json.hpp>

#include "results/json_fields.hpp"
#include "results/run_results.hpp"

namespace litbench {

// The table, in the order the entry lists its keys.
const json_fields::Fields<CaseResult>& case_fields();

// The entry without samples_ns, which are Google Benchmark's "iteration" entries.
nlohmann::json case_entry(const CaseResult& c);
CaseResult case_from(const nlohmann::json& entry, const std::string& where);

// A finding's fields, which make Finding a record of json_fields.
json_fields::Fields<Finding> fields_of(std::type_identity<Finding>);

}  // namespace litbench
