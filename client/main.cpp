// eyeplant: the command-line tool over the eye-plant core.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "eyeplant/common/version.hpp"

namespace {
// Edit distance, for "did you mean".
std::size_t distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> d(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) d[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = d[0];
    d[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = d[j];
      d[j] = std::min({d[j] + 1, d[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return d[b.size()];
}

// A first word that names no subcommand gets a sentence of its own (CLI11 would only say that one is required).
std::string unknown_subcommand(const CLI::App& app, int argc, char** argv) {
  if (argc < 2) return {};
  const std::string word = argv[1];
  for (const CLI::App* sub : app.get_subcommands({}))
    if (sub->get_name() == word) return {};
  if (word == "--help" || word == "-h" || word == "--version") return {};
  std::string best, names;
  std::size_t best_d = 3;  // suggest only near misses
  for (const CLI::App* sub : app.get_subcommands({})) {
    names += (names.empty() ? "" : ", ") + sub->get_name();
    if (const std::size_t d = distance(word, sub->get_name()); d < best_d) best_d = d, best = sub->get_name();
  }
  return (word.rfind('-', 0) == 0 ? "unknown option '" + word + "' before the subcommand"
                                  : "unknown subcommand '" + word + "'") +
         (best.empty() ? "" : " (did you mean '" + best + "'?)") + "; the subcommands are " + names;
}
// An option word the selected subcommand does not know, named with the nearest it knows (CLI11 says only "The
// following arguments were not expected"). Words that are numbers (a value such as -10,5) are not options.
std::string unknown_option(const CLI::App& app, int argc, char** argv) {
  const CLI::App* sub = &app;
  while (!sub->get_subcommands().empty()) sub = sub->get_subcommands().front();
  if (sub == &app) return {};
  std::string path = sub->get_name();
  for (const CLI::App* p = sub->get_parent(); p && p != &app; p = p->get_parent()) path = p->get_name() + " " + path;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--") break;
    if (arg.size() < 2 || arg[0] != '-' || std::isdigit(static_cast<unsigned char>(arg[1])) || arg[1] == '.') continue;
    const std::string word = arg.substr(0, arg.find('='));
    if (sub->get_option_no_throw(word) != nullptr || word == "-h" || word == "--help") continue;
    std::string best;
    std::size_t best_d = 4;  // suggest only near misses
    for (const CLI::Option* o : sub->get_options())
      for (const std::string& n : o->get_lnames())
        if (const std::size_t d = distance(word, "--" + n); d < best_d) best_d = d, best = "--" + n;
    return "unknown option '" + word + "'" + (best.empty() ? "" : " (did you mean '" + best + "'?)") + "; `eyeplant " +
           path + " --help` lists its options";
  }
  return {};
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"eyeplant: simulation of a six-cable biomimetic robotic eye"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("eyeplant ") + eyeplant::kVersion + " (" + eyeplant::kIsa + ")");
  eyeplant::cli::add_config_command(app);
  eyeplant::cli::add_simulate_command(app);
  eyeplant::cli::add_pretension_command(app);
  eyeplant::cli::add_plan_command(app);
  eyeplant::cli::add_surrogate_command(app);
  eyeplant::cli::add_step_command(app);
  eyeplant::cli::add_batch_command(app);
  eyeplant::cli::add_experiment_command(app);
  eyeplant::cli::add_bridge_command(app);
  eyeplant::cli::add_firmware_command(app);
  eyeplant::cli::add_execute_command(app);
  eyeplant::cli::add_status_command(app);
  eyeplant::cli::add_costs_command(app);
  eyeplant::cli::add_sweep_command(app);
  eyeplant::cli::add_fit_command(app);
  eyeplant::cli::add_view_command(app);
  eyeplant::cli::add_atlas_command(app);
  eyeplant::cli::add_identify_command(app);
  spdlog::set_default_logger(spdlog::stderr_color_mt("eyeplant"));
  spdlog::set_pattern("%^%l%$: %v");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::string unknown = unknown_subcommand(app, argc, argv);
    if (unknown.empty() && dynamic_cast<const CLI::ExtrasError*>(&e) != nullptr)
      unknown = unknown_option(app, argc, argv);
    std::cerr << "eyeplant" << (app.get_subcommands().empty() ? "" : " " + app.get_subcommands().front()->get_name())
              << ": " << (unknown.empty() ? e.what() : unknown) << "\n"
              << (unknown.empty() ? "Run with --help for the options.\n" : "");
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "eyeplant " << (app.get_subcommands().empty() ? "" : app.get_subcommands().front()->get_name() + ": ")
              << e.what() << "\n";
    return 1;
  }
  return 0;
}
