#pragma once
/// @file render_loader.hpp
/// indentlab-batch's access to its renderer plugin (ui/render
/// render_plugin.hpp), opened on first use only: a run without frames, film
/// or paper figure never maps VTK, Mesa/LLVM or ICU (docs/reliability.md,
/// "Memory caps").

#include "indentlab/ui/render_plugin.hpp"

namespace indentlab::app {

/// Opens the plugin (once) and returns its functions. The plugin is
/// $INDENTLAB_RENDER_PLUGIN when set, else INDENTLAB_RENDER_PLUGIN_PATH
/// relative to the executable's directory (../lib/indentlab/ in the build
/// tree and in the installed package alike). Throws indentlab::ui::RenderError
/// with one line naming the library and the cause (missing, not loadable,
/// not the renderer, another version).
const ui::RenderApi& render_api();

} // namespace indentlab::app
