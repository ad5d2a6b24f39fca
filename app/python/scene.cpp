/// @file scene.cpp
/// Scenes from Python (bindings.hpp): the presets, a scene from a preset, a
/// file or JSON text with dotted changes, validated as indentlab-batch
/// validates it; the solver's errors raised as the package's exceptions
/// (indentlab/_errors.py) with the program's messages.

#include <string>
#include <utility>
#include <vector>

#include <pybind11/stl.h>

#include "bindings.hpp"
#include "indentlab/error.hpp"
#include "indentlab/field_kind.hpp"
#include "indentlab/scene.hpp"

namespace indentlab::python {

namespace {

/// Sets the Python error `name` of indentlab._errors with the message `what`
/// (and, for SceneError, the key the message is about).
void raise_package_error(const char* name, const char* what, const std::string* key = nullptr) {
  const py::object cls = py::module_::import("indentlab._errors").attr(name);
  const py::object error = cls(what);
  if (key) error.attr("key") = *key;
  PyErr_SetObject(cls.ptr(), error.ptr());
}

void translate_errors(std::exception_ptr p) {
  try {
    if (p) std::rethrow_exception(p);
  } catch (const InputError& e) {
    raise_package_error("SceneError", e.what(), &e.key());
  } catch (const IoError& e) {
    raise_package_error("RunFileError", e.what());
  } catch (const RunError& e) {
    raise_package_error("RunError", e.what());
  } catch (const Error& e) {
    raise_package_error("Error", e.what());
  }
}

/// The scene of `source`: kind "preset" (a name), "file" (a path) or "json" (JSON text).
Scene load_scene(const std::string& kind, const std::string& source) {
  if (kind == "preset") return scene_from_preset(source);
  if (kind == "file") return scene_from_file(source);
  return scene_from_json_text(source, "scene");
}

} // namespace

void bind_scene(py::module_& m) {
  py::register_exception_translator(translate_errors);
  m.def("preset_names", &preset_names, "Names of the built-in presets.");
  m.def(
      "preset_text", [](const std::string& name) { return scene_to_json_text(scene_from_preset(name)); },
      py::arg("name"), "The preset's scene as JSON text (every key).");
  m.def(
      "scene_text",
      [](const std::string& kind, const std::string& source, const std::vector<std::string>& sets) {
        Scene s = load_scene(kind, source);
        for (const auto& assignment : sets)
          apply_set(s, assignment);
        std::vector<std::string> warnings = validate(s);
        return std::make_pair(scene_to_json_text(s), std::move(warnings));
      },
      py::arg("kind"), py::arg("source"), py::arg("sets"),
      "The scene of a preset name, file or JSON text with the KEY=VALUE changes applied in order, "
      "validated: (JSON text of every key, validation warnings).");
  m.def("field_names", &field_names, "Field names of output.fields and Simulation.field.");
}

} // namespace indentlab::python
