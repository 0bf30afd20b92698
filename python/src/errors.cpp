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

}  // namespace

void bind_errors(py::module_& m) {
  py::exception<Error> error(m, "Error");
  error.doc() = "Base of every error sylva raises on purpose; str(e) is the library's message.";
  py::exception<InputError> input_error(m, "InputError", error.ptr());
  input_error.doc() =
      "Bad input: a file, a parameter, a value out of range. The message names the place and the value,\n"
      "e.g. 'experiment.yaml:14:5: leaf.reflectance[2] = 1.3 is above 1'. Attributes file, line and\n"
      "column (None when unknown) give the place when the library knows it.";
  input_error.attr("file") = py::none();
  input_error.attr("line") = py::none();
  input_error.attr("column") = py::none();
  py::exception<IoError> io_error(m, "IoError", error.ptr());
  io_error.doc() = "A file that cannot be read or written.";
  py::exception<LimitError> limit_error(m, "LimitError", error.ptr());
  limit_error.doc() = "A run that would exceed a configured limit (string length, patch count, memory).";
  py::exception<InternalError> internal_error(m, "InternalError", error.ptr());
  internal_error.doc() = "A broken invariant: a bug in sylva, not in the input; please report it.";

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
