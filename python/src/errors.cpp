// Library errors become Python exceptions, translated here once: sylva.Error and one subclass per kind,
// each carrying the library's message (for input errors also the file, line and column).

#include <exception>
#include <sylva/core/error.hpp>

#include "bindings.hpp"

namespace sylva::python {
namespace {

// Raises `type` with the message; an InputError also gets its place as attributes.
void raise(const py::object& type, const Error& e, const std::optional<SourceLocation>& where = {}) {
  py::object exc = type(e.what());
  if (where) {
    exc.attr("file") = where->file.empty() ? py::object(py::none()) : py::object(py::str(where->file));
    exc.attr("line") = where->line > 0 ? py::object(py::int_(where->line)) : py::none();
    exc.attr("column") = where->column > 0 ? py::object(py::int_(where->column)) : py::none();
  }
  PyErr_SetObject(type.ptr(), exc.ptr());
}

// The exception types, never freed: the translator uses them for the life of the interpreter, and freeing
// them at exit would come after the interpreter has finalized.
struct ExceptionTypes {
  py::object error, input_error, io_error, limit_error, internal_error;
};
ExceptionTypes* types = nullptr;

// A new exception class of the module with the given bases (several: InputError is also a ValueError, so
// that code catching Python's own kinds catches sylva's too).
py::object exception_type(py::module_& m, const char* name, const py::tuple& bases, const char* doc) {
  const std::string full = m.attr("__name__").cast<std::string>() + "." + name;
  PyObject* type = PyErr_NewExceptionWithDoc(full.c_str(), doc, bases.ptr(), nullptr);
  if (!type) throw py::error_already_set();
  py::object out = py::reinterpret_steal<py::object>(type);
  m.attr(name) = out;
  return out;
}

}  // namespace

void bind_errors(py::module_& m) {
  const py::object builtins = py::module_::import("builtins");
  const py::object error = exception_type(m, "Error", py::make_tuple(builtins.attr("Exception")),
                                          "Base of every error sylva raises on purpose; str(e) is the library's message.");
  const py::object input_error = exception_type(
      m, "InputError", py::make_tuple(error, builtins.attr("ValueError")),
      "Bad input: a file, a parameter, a value out of range (also a ValueError). The message names the place and\n"
      "the value, e.g. 'experiment.yaml:14:5: leaf.reflectance[2] = 1.3 is above 1'. Attributes file, line and\n"
      "column (None when unknown) give the place when the library knows it.");
  input_error.attr("file") = py::none();
  input_error.attr("line") = py::none();
  input_error.attr("column") = py::none();
  const py::object io_error = exception_type(m, "IoError", py::make_tuple(error, builtins.attr("OSError")),
                                             "A file that cannot be read or written (also an OSError).");
  const py::object limit_error =
      exception_type(m, "LimitError", py::make_tuple(error),
                     "A run that would exceed a configured limit (string length, patch count, memory).");
  const py::object internal_error = exception_type(m, "InternalError", py::make_tuple(error),
                                                   "A broken invariant: a bug in sylva, not in the input; please report it.");

  types = new ExceptionTypes{error, input_error, io_error, limit_error, internal_error};
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      raise(types->input_error, e, e.where());
    } catch (const IoError& e) {
      raise(types->io_error, e);
    } catch (const LimitError& e) {
      raise(types->limit_error, e);
    } catch (const InternalError& e) {
      raise(types->internal_error, e);
    } catch (const Error& e) {
      raise(types->error, e);
    }
  });
}

}  // namespace sylva::python
