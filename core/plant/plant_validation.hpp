// Refuses a physically meaningless plant with a sentence that names the configuration field.
#pragma once

#include "plant/plant_params.hpp"

namespace eyeplant {

// Throws std::invalid_argument("plant configuration: <field> ...") on the first bad value.
void validate_plant_params(const PlantParams& p);

}  // namespace eyeplant
