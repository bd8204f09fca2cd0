#pragma once

#include <stdexcept>
#include <string>

#include <pybind11/pybind11.h>

namespace anmpc::bindings {

void expose_arm(pybind11::module_& m);
void expose_controller(pybind11::module_& m);
void expose_simulator(pybind11::module_& m);

// Construction-time checks raise ValueError (pybind11 maps invalid_argument).
inline void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

}  // namespace anmpc::bindings
