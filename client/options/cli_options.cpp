#include "options/cli_options.hpp"

#include <cmath>
#include <csignal>

#include "eyeplant/plant/plant_config.hpp"
#include "eyeplant/wire/dds_config.hpp"

namespace eyeplant::cli {

namespace {
CLI::Validator number_check(bool strict) {
  return CLI::Validator(
      [strict](std::string& text) -> std::string {
        double v = 0.0;
        std::size_t used = 0;
        try {
          v = std::stod(text, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used != text.size() || !std::isfinite(v)) return "'" + text + "' is not a finite number";
        if (strict ? v <= 0.0 : v < 0.0)
          return std::string("must be ") + (strict ? "greater than 0" : "0 or more") + " (got " + text + ")";
        return "";
      },
      strict ? "POSITIVE" : "NONNEGATIVE", strict ? "positive" : "non-negative");
}

std::atomic<bool> g_stop_requested{false};
void request_stop(int) { g_stop_requested = true; }
}  // namespace

const CLI::Validator& non_negative() {
  static const CLI::Validator v = number_check(false);
  return v;
}

const CLI::Validator& positive() {
  static const CLI::Validator v = number_check(true);
  return v;
}

void add_config_option(CLI::App& cmd, std::string& path, const std::string& help) {
  cmd.add_option("--config", path, help)->check(CLI::ExistingFile);
}

PlantParams plant_params_or_default(const std::string& path) {
  return path.empty() ? default_plant_params() : load_plant_config(path);
}

void add_dds_options(CLI::App& cmd, dds_domainid_t& domain, std::string& dds_config) {
  dds_config = wire::default_dds_config();
  cmd.add_option("--domain", domain, "DDS domain id")->capture_default_str()->check(CLI::Range(0, 230));
  cmd.add_option("--dds-config", dds_config,
                 "Cyclone DDS configuration (XML), e.g. a role's of deploy/security/make-pki.sh")
      ->capture_default_str()
      ->check(CLI::ExistingFile);
}

const std::atomic<bool>& stop_flag_on_signals() {
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  return g_stop_requested;
}

}  // namespace eyeplant::cli
