// What a fit writes of its result (core/experiments/fit.hpp): DIR/fit.json (fitted values, bounds, intervals,
// objective at start and optimum, each column's errors, evaluations, provenance) and DIR/table.csv (every row,
// measured and predicted of every column); and the lines of its cache of evaluations, DIR/evaluations.jsonl.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "eyeplant/analysis/fit_results.hpp"
#include "eyeplant/execution/provenance.hpp"
#include "eyeplant/io/fit_spec_json.hpp"

namespace eyeplant {

// fit.json's content: `provenance` as given, with the spec as given (`spec`) and the data's hash.
nlohmann::json fit_json(const FitProblem& problem, const FitResult& result, const nlohmann::json& spec,
                        const Provenance& provenance);
// DIR/fit.json and DIR/table.csv.
void write_fit_results(const std::filesystem::path& dir, const FitProblem& problem, const FitResult& result,
                       const nlohmann::json& spec, const Provenance& provenance);

// The key of an evaluation in evaluations.jsonl: a hash of what decides its predictions (the planner, the fixed
// parameters, the free ones at `values`, the measures, the rows' starts and goals; not the measured values).
std::string evaluation_key(const FitSpec& spec, std::span<const double> values);
// One line of evaluations.jsonl (its newline included): the key, the parameters, the sources that answered and each
// row's status, amplitude and predicted measures (null where there is none).
std::string evaluation_line(const std::string& key, const FitSpec& spec, std::span<const double> values,
                            const std::set<std::string>& sources, const std::vector<FitPrediction>& rows);

struct HeldEvaluation {
  std::string key;
  std::vector<FitPrediction> rows;
};
// A line read back, or nothing for a line that is not an evaluation of `rows` rows (a line a killed fit left
// half-written, or one of another layout: evaluated again).
std::optional<HeldEvaluation> parse_evaluation_line(const std::string& line, std::size_t rows);

}  // namespace eyeplant
