/// @file render_loader.cpp
/// See render_loader.hpp.

#include "render_loader.hpp"

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <dlfcn.h>

#include "indentlab/error.hpp"
#include "indentlab/ui/offscreen.hpp"

namespace indentlab::app {
namespace {

std::string plugin_path() {
  if (const char* env = std::getenv("INDENTLAB_RENDER_PLUGIN"); env != nullptr && *env != '\0') return env;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::filesystem::path dir = ec ? std::filesystem::path(".") : exe.parent_path();
  return (dir / INDENTLAB_RENDER_PLUGIN_PATH).lexically_normal().string();
}

std::string dlerror_text() {
  const char* text = ::dlerror();
  return text != nullptr ? text : "unknown error";
}

const ui::RenderApi& load(const char* needed_for) {
  const std::string path = plugin_path();
  const std::string what = "cannot load the renderer '" + path + "' (needed for " + needed_for + ")";
  // RTLD_GLOBAL: the renderer checks, through the global lookup scope, that
  // libOSMesa answers the GL calls ahead of libGL (its DT_NEEDED order).
  void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL);
  if (handle == nullptr) throw ui::RenderError(what + ": " + one_line_text(dlerror_text()));
  using Entry = const ui::RenderApi* (*)();
  auto entry = reinterpret_cast<Entry>(::dlsym(handle, "indentlab_render_api"));
  if (entry == nullptr)
    throw ui::RenderError(what + ": it has no indentlab_render_api (not IndentLab's renderer)");
  const ui::RenderApi* api = entry();
  if (api == nullptr || api->version != ui::kRenderApiVersion)
    throw ui::RenderError(what + ": it is version " + std::to_string(api != nullptr ? api->version : 0) +
                          ", this " + std::string(program_invocation_short_name) + " needs version " +
                          std::to_string(ui::kRenderApiVersion));
  // Never closed: its code (vtables, exit handlers) stays in use to the end.
  return *api;
}

} // namespace

const ui::RenderApi& render_api(const char* needed_for) {
  static const ui::RenderApi& api = load(needed_for);
  return api;
}

} // namespace indentlab::app
