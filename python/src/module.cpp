// eyeplant for Python (pybind11): the plant, planners, surrogate, experiments and analyses of core, and the DDS
// client of client/remote. C++ exceptions arrive with their sentence: std::invalid_argument as ValueError, the
// rest as RuntimeError. Long calls release the GIL.
#include "bindings.hpp"
#include "eyeplant/common/version.hpp"

PYBIND11_MODULE(_eyeplant, m) {
  m.doc() = "eyeplant: the six-cable robotic eye's plant, planners and analyses (see the README)";
  m.attr("__version__") = eyeplant::kVersion;
  m.attr("__isa__") = eyeplant::kIsa;  // the instruction set it was compiled for (cmake/isa.cmake)
  eyeplant::py::bind_physics(m);
  eyeplant::py::bind_planning(m);
  auto remote = m.def_submodule("remote", "plans and step sessions on eyeplant servers over DDS");
  eyeplant::py::bind_remote(remote);
}
