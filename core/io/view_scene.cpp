#include "eyeplant/io/view_scene.hpp"

#include <cmath>

#include "eyeplant/common/rotation.hpp"
#include "eyeplant/plant/cable_path.hpp"
#include "eyeplant/plant/pulley.hpp"

namespace eyeplant {

namespace {
nlohmann::json xyz(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
nlohmann::json six(const Vec6& v) { return {v(0), v(1), v(2), v(3), v(4), v(5)}; }
}  // namespace

nlohmann::json view_scene(const PlantModel& model, double tension_scale_n, const std::optional<ListingFit>& plane) {
  const PlantParams& p = model.params();
  nlohmann::json scene = {{"eye_radius_m", p.eye_radius},
                          {"cable_wrapping", p.cable_wrapping},
                          {"head", p.head.enabled},
                          {"tension_scale_n", tension_scale_n},
                          {"cables", nlohmann::json::array()}};
  for (int m = 0; m < kCables; ++m)
    scene["cables"].push_back({{"name", kCableNames[m]}, {"head_point", xyz(p.cables[m].head_insertion)}});
  scene["pulleys"] = p.pulleys.enabled ? nlohmann::json{{"fraction", p.pulleys.fraction}} : nlohmann::json(nullptr);
  if (plane) {
    // 001 eq. 11: r_x = alpha r_y + beta r_z; the plane's normal in rotation-vector space is the primary direction
    const Vec3 normal = Vec3(1.0, -plane->alpha, -plane->beta).normalized();
    scene["listing"] = {
        {"alpha", plane->alpha}, {"beta", plane->beta}, {"width_deg", plane->width_deg}, {"normal", xyz(normal)}};
  } else {
    scene["listing"] = nullptr;
  }
  return scene;
}

nlohmann::json view_frame(const PlantModel& model, const Sample& s, bool tensions_known, const Vec6* u) {
  const PlantParams& p = model.params();
  const Mat3 r_he = quat_from_rvec(s.r).toRotationMatrix();
  Vec6 tension = s.tension;
  std::uint8_t slack = s.slack_mask;
  if (!tensions_known && u) {
    PlantData d;
    model.eval_cables(r_he, *u, d);
    tension = d.tension;
    slack = d.slack_mask;
  }
  const bool known = tensions_known || u;
  nlohmann::json cables = nlohmann::json::array();
  for (int m = 0; m < kCables; ++m) {
    // insertion -> (around the globe) -> the rectus's pulley, if any -> head point, as the plant runs it
    const bool pulley = p.pulleys.enabled && m < kRecti;
    const Vec3 end =
        pulley ? pulley_point(r_he, p.pulleys.position[m], p.pulleys.fraction) : p.cables[m].head_insertion;
    std::vector<Vec3> points = cable_points(r_he * p.cables[m].eye_insertion, end, p.cable_wrapping);
    if (pulley) points.push_back(p.cables[m].head_insertion);
    nlohmann::json path = nlohmann::json::array();
    for (const Vec3& x : points) path.push_back(xyz(x));
    nlohmann::json c = {{"path", path}, {"tension", nullptr}, {"slack", nullptr}};
    if (known) {
      c["tension"] = tension(m);
      c["slack"] = ((slack >> m) & 1u) != 0;
    }
    cables.push_back(std::move(c));
  }
  return {{"t_ms", s.t_ms},
          {"r", xyz(s.r)},
          {"deg", {azimuth_deg(s.r), elevation_deg(s.r), torsion_deg(s.r)}},
          {"w", xyz(s.omega)},
          {"u", u ? six(*u) : nlohmann::json(nullptr)},
          {"cables", cables}};
}

ViewReplay view_replay(const PlantModel& model, const std::vector<Sample>& samples, const std::vector<Vec6>& commands,
                       bool tensions_known) {
  ViewReplay out;
  out.frames = nlohmann::json::array();
  double largest = 10.0;
  std::vector<Vec3> orientations;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const Vec6* u = k < commands.size() ? &commands[k] : nullptr;
    nlohmann::json f = view_frame(model, samples[k], tensions_known, u);
    for (const auto& c : f["cables"])
      if (c["tension"].is_number()) largest = std::max(largest, c["tension"].get<double>());
    out.frames.push_back(std::move(f));
    orientations.push_back(samples[k].r);
  }
  std::optional<ListingFit> plane;
  if (orientations.size() >= 3) plane = fit_listing_plane(orientations, 1);
  out.scene = view_scene(model, std::ceil(largest), plane);
  return out;
}

}  // namespace eyeplant
