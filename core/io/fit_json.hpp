// What a fit writes of its result (core/experiments/fit.hpp): DIR/fit.json (fitted values, bounds, intervals,
// objective at start and optimum, each column's errors, evaluations, provenance) and DIR/table.csv (every row,
// measured and predicted of every column).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

#include "eyeplant/analysis/fit_results.hpp"
#include "eyeplant/execution/provenance.hpp"

namespace eyeplant {

// fit.json's content: `provenance` as given, with the spec as given (`spec`) and the data's hash.
nlohmann::json fit_json(const FitProblem& problem, const FitResult& result, const nlohmann::json& spec,
                        const Provenance& provenance);
// DIR/fit.json and DIR/table.csv.
void write_fit_results(const std::filesystem::path& dir, const FitProblem& problem, const FitResult& result,
                       const nlohmann::json& spec, const Provenance& provenance);

}  // namespace eyeplant
