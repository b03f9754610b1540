// `eyeplant pretension`: the motor angles that hold the eye at rest at an orientation (000 eq. 28).
#include <cstdio>
#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "commands.hpp"
#include "eyeplant/common/printed.hpp"
#include "eyeplant/pretension/pretension.hpp"

namespace eyeplant::cli {

namespace {
struct PretensionCmd {
  std::string rvec = "0,0,0", config;
  double theta = 2.0;
  bool json = false;
};

void run(const PretensionCmd& o) {
  const PlantModel model(plant_params_or_default(o.config));
  const PretensionSolver solver(model, PretensionOptions{.theta = o.theta});
  const Pretension p = solver.solve(parse_vec3(o.rvec, "--rvec"));
  if (o.json) {
    nlohmann::json j;
    j["rvec"] = {p.rvec.x(), p.rvec.y(), p.rvec.z()};
    for (int m = 0; m < kCables; ++m) {
      j["u_rad"][std::string(kCableNames[m])] = p.u(m);
      j["tension_N"][std::string(kCableNames[m])] = p.tension(m);
    }
    j["residual_torque_N_m"] = {p.residual_torque.x(), p.residual_torque.y(), p.residual_torque.z()};
    j["theta_rad"] = o.theta;
    std::printf("%s\n", j.dump(2).c_str());
    return;
  }
  std::printf("pretension at r = [%.5f, %.5f, %.5f] half-rad (azimuth %.2f, elevation %.2f deg), theta %.2f rad\n",
              printed(p.rvec.x(), 5), printed(p.rvec.y(), 5), printed(p.rvec.z(), 5), printed(azimuth_deg(p.rvec), 2),
              printed(elevation_deg(p.rvec), 2), o.theta);
  std::printf("cable      u (rad)   tension (N)\n");
  for (int m = 0; m < kCables; ++m)
    std::printf("%-6s %10.4f %13.4f\n", std::string(kCableNames[m]).c_str(), printed(p.u(m), 4),
                printed(p.tension(m), 4));
  std::printf("residual torque |tau| = %.3g N m\n", p.residual_torque.norm());
}
}  // namespace

void add_pretension_command(CLI::App& app) {
  auto o = std::make_shared<PretensionCmd>();
  auto* cmd = app.add_subcommand("pretension", "Motor angles that hold the eye at rest at an orientation (000 eq. 28)");
  cmd->add_option("--rvec", o->rvec, "orientation rx,ry,rz (half-radians)")->capture_default_str();
  cmd->add_option("--theta", o->theta, "pair-sum bound: each antagonist pair sums to at least 2 theta (rad)")
      ->capture_default_str()
      ->check(non_negative());
  cmd->add_flag("--json", o->json, "print JSON");
  add_config_option(*cmd, o->config);
  cmd->callback([o] { run(*o); });
}

}  // namespace eyeplant::cli
