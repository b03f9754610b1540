// The parts of the eyeplant module, each bound by its own file.
#pragma once

#include <pybind11/pybind11.h>

namespace eyeplant::py {

void bind_physics(pybind11::module_& m);   // Plant, simulate, pretension, linearize, analyses
void bind_planning(pybind11::module_& m);  // Planners, plan, Surrogate, train_surrogate, experiment
void bind_remote(pybind11::module_& m);    // remote.Client over DDS

}  // namespace eyeplant::py
