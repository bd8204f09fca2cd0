// Python values into the core's types, refused with a message naming the field.
#include <cstring>

#include <pybind11/numpy.h>

#include "expose.hpp"

namespace py = pybind11;

namespace anmpc::bindings {

namespace {

// A real number: float, int or a numpy real scalar; not bool, complex or text.
bool read_real(PyObject* item, double& out) {
  if (PyFloat_Check(item)) {
    out = PyFloat_AS_DOUBLE(item);
    return true;
  }
  if (PyBool_Check(item) || PyComplex_Check(item) || PyUnicode_Check(item) || PyBytes_Check(item)) {
    return false;
  }
  static const py::handle real = py::object(py::module_::import("numbers").attr("Real")).release();
  static const py::handle numpy_bool = py::object(py::module_::import("numpy").attr("bool_")).release();
  if (PyObject_IsInstance(item, real.ptr()) != 1 || PyObject_IsInstance(item, numpy_bool.ptr()) == 1) {
    PyErr_Clear();
    return false;
  }
  out = PyFloat_AsDouble(item);
  if (out == -1.0 && PyErr_Occurred()) {
    PyErr_Clear();
    return false;
  }
  return true;
}

[[noreturn]] void refuse_pair(const char* name, py::handle value) {
  throw std::invalid_argument(std::string(name) + ": needs two real numbers (joint 1, joint 2), got " +
                              py::repr(value).cast<std::string>());
}

}  // namespace

Vec2 as_pair(const char* name, py::handle value) {
  Vec2 out;
  if (PyList_Check(value.ptr()) || PyTuple_Check(value.ptr())) {
    if (PySequence_Fast_GET_SIZE(value.ptr()) != 2) refuse_pair(name, value);
    PyObject** items = PySequence_Fast_ITEMS(value.ptr());
    if (!read_real(items[0], out(0)) || !read_real(items[1], out(1))) refuse_pair(name, value);
    return out;
  }
  // float64 in native byte order (a row of a log, most often): read in place.
  // The general path below costs ~0.1 us an argument in dtype and cast objects.
  if (py::array_t<double>::check_(value)) {
    const auto* array = py::detail::array_proxy(value.ptr());
    if (array->nd != 1 || array->dimensions[0] != 2) refuse_pair(name, value);
    std::memcpy(&out(0), array->data, sizeof(double));  // memcpy: a view may be unaligned
    std::memcpy(&out(1), array->data + array->strides[0], sizeof(double));
    return out;
  }
  if (py::isinstance<py::array>(value)) {
    const auto array = py::reinterpret_borrow<py::array>(value);
    const char kind = array.dtype().kind();
    if (array.ndim() != 1 || array.size() != 2 || (kind != 'f' && kind != 'i' && kind != 'u')) {
      refuse_pair(name, value);
    }
    const auto doubles = py::array_t<double, py::array::forcecast>::ensure(array);
    out << doubles.at(0), doubles.at(1);
    return out;
  }
  refuse_pair(name, value);
}

py::object RefusePickle::operator()(py::handle self) const {
  throw py::type_error(std::string("cannot pickle ") + Py_TYPE(self.ptr())->tp_name + ": " + why);
}

}  // namespace anmpc::bindings
