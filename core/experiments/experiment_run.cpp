#include "experiments/experiment_run.hpp"

#include <algorithm>
#include <fstream>
#include <stdexcept>

#include "experiments/preferred_torsion.hpp"

namespace eyeplant {

const std::vector<std::string>& experiment_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n = paradigm_names();
    for (const char* s : {"stimulation-lr-mr", "stimulation-so", "half-angle", "preferred-torsion"}) n.push_back(s);
    return n;
  }();
  return names;
}

bool is_paradigm(const std::string& name) {
  const auto& p = paradigm_names();
  return std::find(p.begin(), p.end(), name) != p.end();
}

void check_experiment_name(const std::string& name) {
  const auto& all = experiment_names();
  if (std::find(all.begin(), all.end(), name) != all.end()) return;
  std::string known;
  for (const auto& n : all) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown experiment '" + name + "' (known: " + known + ")");
}

nlohmann::json run_experiment(const ExperimentSetup& s, SaccadeService* saccades, const PhysicsRun& physics, const ExperimentProgress& progress) {
  check_experiment_name(s.name);
  std::filesystem::create_directories(s.out);
  if (is_paradigm(s.name)) {
    if (!saccades) throw std::invalid_argument("the paradigm " + s.name + " needs a planner to plan its saccades");
    const Paradigm p = make_paradigm(s.name, s.seed);
    const std::vector<SaccadeRecord> records = run_paradigm(*saccades, p, s.out, progress, s.base);
    nlohmann::json summary = write_results(s.out, records, s.name, s.provenance);
    summary["planned"] = p.goals.size();
    return summary;
  }
  const PlantModel model(s.plant);
  const PretensionSolver pre(model);
  nlohmann::json summary;
  if (s.name == "preferred-torsion") {
    summary = preferred_torsion(pre, s.out);
    summary["comparison"] = compare_preferred_torsion_with_seeds(summary);
  } else {
    summary = s.name == "stimulation-lr-mr" ? stimulation_lr_mr(pre, physics, s.out)
              : s.name == "stimulation-so"  ? stimulation_so(pre, physics, s.out)
                                            : half_angle(pre, physics, s.out);
    summary["comparison"] = compare_stimulation_with_seeds(summary, s.name);
  }
  summary["provenance"] = s.provenance;
  std::ofstream(s.out / "summary.json") << summary.dump(2) << "\n";
  return summary;
}

}  // namespace eyeplant
