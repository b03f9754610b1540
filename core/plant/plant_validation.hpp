// Refuses a physically meaningless plant with a sentence that names the configuration field.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "eyeplant/plant/plant_params.hpp"

namespace eyeplant {

// Throws std::invalid_argument("plant configuration: '<field>' <why>"): the one sentence of a bad field.
[[noreturn]] void refuse_plant_field(const std::string& field, const std::string& why);

// Throws std::invalid_argument("plant configuration: <field> ...") on the first bad value.
void validate_plant_params(const PlantParams& p);

// The accepted range of a numeric field, in the configuration file's units, bounds included (README "Plant
// configuration"): what the dynamics, the integrators and the planners are made for, wide enough for any plant
// of the eye's size and far from where numbers stop being finite. A vector field's bound holds for each
// element; `<cable>` stands for each cable's name.
struct PlantFieldRange {
  std::string_view field, unit;
  double min, max;
};
const std::vector<PlantFieldRange>& plant_field_ranges();
// The range of that field (as plant_field_ranges() names it); throws std::logic_error for another.
const PlantFieldRange& plant_field_range(std::string_view field);
// Empty, or "plant configuration: 'F' is V, outside the accepted MIN .. MAX UNIT" (`name`: the field as
// written, e.g. with its cable and element).
std::string plant_range_violation(const PlantFieldRange& r, const std::string& name, double v);

}  // namespace eyeplant
