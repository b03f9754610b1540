// Whatever plans and executes a paradigm's saccades: this process (LocalSaccades), the servers over DDS
// (client/remote), or a robot through the bridge. A paradigm run (experiment.hpp) is the same code whichever it is.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "eyeplant/execution/saccade.hpp"

namespace eyeplant {

class SaccadeService {
 public:
  using Done = std::function<void(std::size_t index, Saccade saccade, const std::string& source)>;
  virtual ~SaccadeService() = default;
  // Plans and executes every request, as many at once as the service can; done() is called once per request as
  // it completes, in any order, never from two threads at once. `source` names who did it (saccades.csv).
  virtual void run(const std::vector<PlanRequest>& requests, const Done& done) = 0;
};

// In this process: one planner on its plant, `threads` saccades at once (plans are deterministic, so the results do
// not depend on the number of threads).
class LocalSaccades final : public SaccadeService {
 public:
  LocalSaccades(const Planner& planner, const PlantModel& model, int threads = 1);
  void run(const std::vector<PlanRequest>& requests, const Done& done) override;

 private:
  const Planner& planner_;
  const PlantModel& model_;
  int threads_;
};

}  // namespace eyeplant
