/// @file validate_output.cpp
/// Validation of output and receivers (validation.hpp).

#include <algorithm>
#include <cstddef>

#include <nlohmann/json.hpp>

#include "indentlab/error.hpp"
#include "schema.hpp"
#include "text.hpp"
#include "validation.hpp"

namespace indentlab::scene_detail {

using nlohmann::json;

namespace {

constexpr std::size_t kMaxReceivers = 256;

} // namespace

void check_output(const Scene& s) {
  if (!(s.output.snapshot_interval >= 0.0))
    throw InputError("output.snapshot_interval",
                     "output.snapshot_interval = " + fmt(s.output.snapshot_interval) +
                         ": allowed range >= 0 (0: no snapshots)");
  if (s.output.surface_every < 1)
    throw InputError("output.surface_every",
                     "output.surface_every = " + std::to_string(s.output.surface_every) +
                         ": allowed range >= 1");
  {
    const auto& known = field_names();
    for (std::size_t i = 0; i < s.output.fields.size(); ++i) {
      const std::string& f = s.output.fields[i];
      const std::string k = "output.fields[" + std::to_string(i) + "]";
      if (std::find(known.begin(), known.end(), f) == known.end())
        throw InputError(k, k + " = " + show(json(f)) + ": unknown field; allowed: " + join(known));
      if (std::find(s.output.fields.begin(), s.output.fields.begin() + static_cast<long>(i), f) !=
          s.output.fields.begin() + static_cast<long>(i))
        throw InputError(k, k + " = " + show(json(f)) + ": field listed twice");
    }
  }

  {
    const auto& known = field_names();
    for (std::size_t i = 0; i < s.output.receiver_fields.size(); ++i) {
      const std::string& f = s.output.receiver_fields[i];
      const std::string k = "output.receiver_fields[" + std::to_string(i) + "]";
      if (std::find(known.begin(), known.end(), f) == known.end())
        throw InputError(k, k + " = " + show(json(f)) + ": unknown field; allowed: " + join(known));
      if (f == "u" || f == "v")
        throw InputError(k,
                         k + " = " + show(json(f)) + ": u and v are always recorded; list other fields here");
      if (std::find(s.output.receiver_fields.begin(), s.output.receiver_fields.begin() + static_cast<long>(i),
                    f) != s.output.receiver_fields.begin() + static_cast<long>(i))
        throw InputError(k, k + " = " + show(json(f)) + ": field listed twice");
    }
  }
}

void check_receivers(const Scene& s) {
  // Receivers: inside the computed half domain x >= 0 (the other half is its
  // mirror image, section 3.3).
  if (s.receivers.size() > kMaxReceivers)
    throw InputError("receivers", "receivers has " + std::to_string(s.receivers.size()) +
                                      " points: at most " + std::to_string(kMaxReceivers) + " are allowed");
  // A sliding punch computes the whole width, x in [-width, width].
  const double x_min = s.sliding() ? -s.grid.width : 0.0;
  for (std::size_t i = 0; i < s.receivers.size(); ++i) {
    const auto& [x, y] = s.receivers[i];
    if (!(x >= x_min && x <= s.grid.width && y >= 0.0 && y <= s.grid.depth)) {
      const std::string k = "receivers[" + std::to_string(i) + "]";
      throw InputError(k, k + " = " + pair_text(s.receivers[i]) +
                              ": outside the computed domain; allowed x in [" +
                              (s.sliding() ? "-grid.width" : "0") + ", grid.width = " + fmt(s.grid.width) +
                              "], y in [0, grid.depth = " + fmt(s.grid.depth) + "]");
    }
  }
}

} // namespace indentlab::scene_detail
