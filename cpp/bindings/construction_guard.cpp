// Objects of the bound classes exist only constructed, and are constructed once.
//
// pybind11 allocates the Python object in tp_new and constructs the C++ one in
// __init__: `Type.__new__(Type)` alone hands out a wrapper over raw memory
// (a crash or garbage on first use), and a second `x.__init__(...)` is
// silently ignored. Here tp_new runs only inside a call of the class (the
// metaclass's __call__ permits it), and __init__ on a constructed object
// raises TypeError.
#include <deque>
#include <string>

#include "expose.hpp"

namespace py = pybind11;

namespace anmpc::bindings {

namespace {

// Set by the metaclass's __call__ for the one tp_new it leads to.
thread_local bool new_permitted = false;

class PermitNew {
 public:
  PermitNew() : previous_(new_permitted) { new_permitted = true; }
  ~PermitNew() { new_permitted = previous_; }
  PermitNew(const PermitNew&) = delete;
  PermitNew& operator=(const PermitNew&) = delete;

 private:
  bool previous_;
};

extern "C" PyObject* guarded_tp_new(PyTypeObject* type, PyObject* args, PyObject* kwargs) {
  if (!new_permitted) {
    PyErr_Format(PyExc_TypeError,
                 "%s.__new__: build it by calling %s(...); __new__ alone leaves it unconstructed",
                 type->tp_name, type->tp_name);
    return nullptr;
  }
  new_permitted = false;
  return py::detail::pybind11_object_new(type, args, kwargs);
}

bool constructed(PyObject* self) {
  if (!PyObject_TypeCheck(self, reinterpret_cast<PyTypeObject*>(py::detail::get_internals().instance_base))) {
    return false;
  }
  for (const auto& v_h : py::detail::values_and_holders(reinterpret_cast<py::detail::instance*>(self))) {
    if (v_h.holder_constructed()) return true;
  }
  return false;
}

// `original` is the class's pybind11 __init__; args[0] is the object.
extern "C" PyObject* guarded_init(PyObject* original, PyObject* args, PyObject* kwargs) {
  if (PyTuple_GET_SIZE(args) > 0 && constructed(PyTuple_GET_ITEM(args, 0))) {
    PyErr_Format(PyExc_TypeError, "%s.__init__: already constructed; build a new one instead",
                 Py_TYPE(PyTuple_GET_ITEM(args, 0))->tp_name);
    return nullptr;
  }
  return PyObject_Call(original, args, kwargs);
}

// The wrapper keeps the original's docstring (its signatures, which help()
// and the stub generator read). Method definitions must outlive the module.
void guard_init(PyTypeObject* type) {
  static std::deque<std::string> docs;
  static std::deque<PyMethodDef> definitions;
  py::handle cls(reinterpret_cast<PyObject*>(type));
  py::object original = cls.attr("__dict__")["__init__"];
  docs.push_back(py::str(original.attr("__doc__")).cast<std::string>());
  definitions.push_back({"__init__", reinterpret_cast<PyCFunction>(reinterpret_cast<void (*)()>(guarded_init)),
                         METH_VARARGS | METH_KEYWORDS, docs.back().c_str()});
  py::object function = py::reinterpret_steal<py::object>(PyCFunction_New(&definitions.back(), original.ptr()));
  if (!function) throw py::error_already_set();
  py::object method = py::reinterpret_steal<py::object>(PyInstanceMethod_New(function.ptr()));
  if (!method) throw py::error_already_set();
  cls.attr("__init__") = method;
}

}  // namespace

py::metaclass guarded_metaclass() {
  static py::object meta = [] {
    py::handle base(reinterpret_cast<PyObject*>(py::detail::get_internals().default_metaclass));
    py::dict names;
    names["__module__"] = "anmpc._core";
    py::object type = py::reinterpret_borrow<py::object>(reinterpret_cast<PyObject*>(&PyType_Type));
    py::object created = type("guarded_type", py::make_tuple(base), names);
    created.attr("__call__") = py::cpp_function(
        [](py::handle cls, py::args args, py::kwargs kwargs) {
          PyObject* self;
          {
            PermitNew permit;
            self = py::detail::pybind11_meta_call(cls.ptr(), args.ptr(), kwargs.ptr());
          }
          if (self == nullptr) throw py::error_already_set();
          return py::reinterpret_steal<py::object>(self);
        },
        py::is_method(created), py::name("__call__"));
    return created;
  }();
  return py::metaclass(meta);
}

py::custom_type_setup guarded_new() {
  return py::custom_type_setup([](PyHeapTypeObject* heap_type) { heap_type->ht_type.tp_new = guarded_tp_new; });
}

void guard_inits(py::module_& m) {
  py::handle meta = guarded_metaclass().value;
  for (const auto& item : m.attr("__dict__").cast<py::dict>()) {
    if (!PyType_Check(item.second.ptr()) || !py::isinstance(item.second, meta)) continue;
    if (!item.second.attr("__dict__").contains("__init__")) continue;
    guard_init(reinterpret_cast<PyTypeObject*>(item.second.ptr()));
  }
}

}  // namespace anmpc::bindings
