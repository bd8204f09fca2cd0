// The compiled module anmpc._core: one expose_* file per topic.
#include <pybind11/pybind11.h>

#include "expose.hpp"

// The bindings speak double: the Python module is built on the double core.
static_assert(sizeof(anmpc::Real) == sizeof(double), "anmpc._core needs the double-precision core");

PYBIND11_MODULE(_core, m) {
  m.doc() = "anmpc C++ core: arm model, plant, ANMPC controller and simulator";
  m.attr("__version__") = ANMPC_VERSION;  // pyproject.toml's, through CMake
  anmpc::bindings::expose_arm(m);
  anmpc::bindings::expose_controller(m);
  anmpc::bindings::expose_simulator(m);
  anmpc::bindings::expose_serial_arm(m);
  anmpc::bindings::expose_serial_chain(m);
  anmpc::bindings::guard_inits(m);
}
