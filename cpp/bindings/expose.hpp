#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

#include <pybind11/native_enum.h>
#include <pybind11/pybind11.h>

#include "anmpc/types.hpp"

namespace anmpc::bindings {

void expose_arm(pybind11::module_& m);
void expose_controller(pybind11::module_& m);
void expose_simulator(pybind11::module_& m);
void expose_serial_arm(pybind11::module_& m);
void expose_serial_chain(pybind11::module_& m);

// Construction-time checks raise ValueError (pybind11 maps invalid_argument).
inline void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

// A C++ enum as a Python enum (base "enum.IntEnum" or "enum.Enum"), its names
// taken from the array defined next to it in the core.
template <class E, std::size_t N>
void expose_enum(pybind11::module_& m, const char* name, const char* const (&names)[N],
                 const char* base, const char* doc = "") {
  pybind11::native_enum<E> e(m, name, base, doc);
  for (std::size_t i = 0; i < N; ++i) e.value(names[i], static_cast<E>(i));
  e.finalize();
}

// Two real numbers (joint 1, joint 2) from a sequence or a real numpy array;
// ValueError naming `name` for anything else (complex, strings, bools, wrong length).
Vec2 as_pair(const char* name, pybind11::handle value);

// A __reduce__ that refuses pickling, under every protocol, with TypeError and `why`.
struct RefusePickle {
  const char* why;
  pybind11::object operator()(pybind11::handle self) const;
};
inline RefusePickle refuse_pickle(const char* why) { return RefusePickle{why}; }

// Every bound class is built with these two: the object can then be made only
// by calling its class, so `Type.__new__(Type)` cannot hand out a wrapper whose
// C++ object was never constructed (construction_guard.cpp).
pybind11::metaclass guarded_metaclass();
pybind11::custom_type_setup guarded_new();
// Replaces each guarded class's __init__ by one that refuses a constructed
// object; called once all classes are defined.
void guard_inits(pybind11::module_& m);

// py::class_ with the construction guard: every bound class is made with it.
template <class T, class... Options>
pybind11::class_<T, Options...> guarded_class(pybind11::handle scope, const char* name,
                                              const char* doc = "") {
  return pybind11::class_<T, Options...>(scope, name, doc, guarded_metaclass(), guarded_new());
}

}  // namespace anmpc::bindings
