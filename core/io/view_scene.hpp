// What the 3D view draws (003 section 5.2 built it in RViz, because slack could not be understood from plots), as
// JSON for its page: the scene that stays (globe, head points, Listing's plane) and one frame per state (the
// orientation, each cable's path from its insertion to its head point with its tension and slack, the command).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>

#include "eyeplant/analysis/population.hpp"
#include "eyeplant/plant/plant_model.hpp"

namespace eyeplant {

// tension_scale_n: the tension the colour scale ends at (N). plane: Listing's plane to draw as a disc, if any.
nlohmann::json view_scene(const PlantModel& model, double tension_scale_n, const std::optional<ListingFit>& plane);

// One state. Tensions and slack come from the sample when `tensions_known`, else from the plant under `u` when given,
// else are null; a cable's path is wrapped where the plant wraps it. Head-frame metres, the page's units.
nlohmann::json view_frame(const PlantModel& model, const Sample& s, bool tensions_known, const Vec6* u);

// The frames of a whole trajectory (a replay), with the scene's tension scale (the largest tension, at least 10 N)
// and Listing's plane fitted through its samples.
struct ViewReplay {
  nlohmann::json scene, frames;
};
ViewReplay view_replay(const PlantModel& model, const std::vector<Sample>& samples, const std::vector<Vec6>& commands,
                       bool tensions_known);

}  // namespace eyeplant
