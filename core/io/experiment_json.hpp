// The experiments' results (analysis/experiment_results.hpp) as summary.json carries them: a fit as {intercept,
// slope, r2, n}, a plane as {alpha, beta, tilt_xy_deg, tilt_xz_deg, width_deg, primary_position_deg, n}, a value
// that could not be measured (NaN) as null.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "eyeplant/analysis/experiment_results.hpp"
#include "eyeplant/execution/provenance.hpp"

namespace eyeplant {

nlohmann::json result_json(const StimulationLrMrResult& r);
nlohmann::json result_json(const StimulationSoResult& r);
nlohmann::json result_json(const HalfAngleResult& r);
nlohmann::json result_json(const PreferredTorsionResult& r);
nlohmann::json result_json(const MotorNoiseResult& r);
nlohmann::json result_json(const SpeedProfile& p);
// An object, a headline's name to its value.
nlohmann::json headlines_json(const Headlines& h);
// Its headlines back, by name (a null value as NaN).
Headlines headlines_from_json(const nlohmann::json& h);

// summary.json of an experiment: what it found (a paradigm's analysis with `paradigm` and `planned`, its saccades those
// whose plan failed included), `comparison`, the headlines when there are any, and what made it (`provenance`).
nlohmann::json experiment_summary_json(const ExperimentFindings& findings, const Provenance& provenance);

}  // namespace eyeplant
