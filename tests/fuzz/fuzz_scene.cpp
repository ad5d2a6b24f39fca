// libFuzzer target over the scene reader and validator.
//
// Input: bytes split at NUL. The first piece is scene JSON text (the seed
// corpus is resources/scenes/*.json, so a preset is a valid input); every
// further piece is one --set assignment "key=value". When the JSON does not
// parse, the assignments are applied to the default scene, so that both
// readers are exercised on every input.
//
// Oracles (a violation aborts, which libFuzzer reports as a crash):
//   - only indentlab::InputError escapes the reader, apply_set and validate;
//   - every InputError has a non-empty key, its message names the key, and
//     the message is one line of valid UTF-8 (the batch runner prints it as
//     one line);
//   - a scene that validates serialises and reads back to the same JSON and
//     validates again;
//   - a validated scene small enough to run cheaply constructs a Simulation
//     and takes a few steps without throwing anything but RunError.
//
// Built by scripts/fuzz.sh with clang -fsanitize=fuzzer,address,undefined;
// with any compiler it is also linked with replay_main.cpp into a corpus
// replay test (ctest label quick).

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <string_view>
#include <vector>

#include "indentlab/error.hpp"
#include "indentlab/scene.hpp"
#include "indentlab/simulation.hpp"

namespace {

/// Bytes outside printable ASCII as \xNN, for the report.
std::string escaped(const std::string& s) {
  std::string out;
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c < 0x7f) {
      out += ch;
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", static_cast<unsigned>(c));
      out += buf;
    }
  }
  return out;
}

[[noreturn]] void fail(const std::string& what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_scene: %s: %s\n", what.c_str(), escaped(detail).c_str());
  std::fflush(stderr);
  std::abort();
}

bool valid_utf8(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    std::size_t len = c < 0x80             ? 1
                      : (c & 0xE0) == 0xC0 ? 2
                      : (c & 0xF0) == 0xE0 ? 3
                      : (c & 0xF8) == 0xF0 ? 4
                                           : 0;
    if (len == 0 || i + len > s.size()) return false;
    std::uint32_t cp = len == 1 ? c : len == 2 ? (c & 0x1Fu) : len == 3 ? (c & 0x0Fu) : (c & 0x07u);
    for (std::size_t k = 1; k < len; ++k) {
      const auto cc = static_cast<unsigned char>(s[i + k]);
      if ((cc & 0xC0) != 0x80) return false;
      cp = (cp << 6) | (cc & 0x3Fu);
    }
    if ((len == 2 && cp < 0x80) || (len == 3 && cp < 0x800) || (len == 4 && cp < 0x10000) || cp > 0x10FFFF ||
        (cp >= 0xD800 && cp <= 0xDFFF))
      return false;
    i += len;
  }
  return true;
}

void check_rejection(const indentlab::InputError& e, const char* where) {
  const std::string msg = e.what();
  if (e.key().empty()) fail(where, "InputError without a key: " + msg);
  if (msg.find(e.key()) == std::string::npos)
    fail(where, "message does not name the key '" + e.key() + "': " + msg);
  if (msg.empty()) fail(where, "empty message");
  if (!valid_utf8(msg)) fail(where, "message is not valid UTF-8: " + msg);
  for (const char ch : msg)
    if (static_cast<unsigned char>(ch) < 0x20) fail(where, "message is not a single line: " + msg);
}

/// Runs f; InputError is checked and reported as false, anything else aborts.
template <class F> bool guarded(const char* where, F&& f) {
  try {
    f();
    return true;
  } catch (const indentlab::InputError& e) {
    check_rejection(e, where);
    return false;
  } catch (const std::exception& e) {
    fail(where, std::string("unexpected exception: ") + e.what());
  } catch (...) {
    fail(where, "unexpected non-standard exception");
  }
}

void run_a_little(indentlab::Scene s) {
  using namespace indentlab;
  if (static_cast<double>(s.nx()) * s.ny() > 2500.0) return;
  s.scheme.threads = 1;
  try {
    Simulation sim(s);
    for (int k = 0; k < 3 && !sim.finished(); ++k)
      sim.step();
    (void)sim.load();
    (void)sim.edge_subgrid();
  } catch (const RunError&) {
    // Divergence is reported, which is what it should do.
  } catch (const std::exception& e) {
    fail("simulation", std::string("a validated scene threw: ") + e.what());
  }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace indentlab;
  if (size > 64 * 1024) return 0; // the presets are < 1 KiB; keep iterations fast
  const std::string input(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> pieces;
  std::size_t start = 0;
  while (true) {
    const std::size_t nul = input.find('\0', start);
    pieces.push_back(input.substr(start, nul == std::string::npos ? std::string::npos : nul - start));
    if (nul == std::string::npos) break;
    start = nul + 1;
  }
  if (pieces.size() > 32) pieces.resize(32);

  Scene scene;
  guarded("scene_from_json_text", [&] { scene = scene_from_json_text(pieces[0], "fuzz"); });
  for (std::size_t k = 1; k < pieces.size(); ++k) {
    Scene before = scene;
    // A rejected assignment leaves the scene as it was (strong guarantee).
    if (!guarded("apply_set", [&] { apply_set(scene, pieces[k]); }) &&
        scene_to_json_text(scene) != scene_to_json_text(before))
      fail("apply_set", "a rejected assignment changed the scene: " + pieces[k]);
  }
  std::vector<std::string> warnings;
  if (!guarded("validate", [&] { warnings = validate(scene); })) return 0;
  for (const auto& w : warnings)
    if (w.empty() || !valid_utf8(w)) fail("validate", "empty or non-UTF-8 warning");

  // A valid scene round-trips through its JSON text and stays valid.
  const std::string text = scene_to_json_text(scene);
  Scene back;
  if (!guarded("round trip", [&] { back = scene_from_json_text(text, "round trip"); }))
    fail("round trip", "the serialised scene does not read back: " + text);
  if (scene_to_json_text(back) != text) fail("round trip", "the scene changed: " + text);
  if (!guarded("round trip validate", [&] { validate(back); }))
    fail("round trip", "the serialised scene does not validate: " + text);

  // Derived figures are sane for a valid scene.
  if (scene.nx() < 5 || scene.ny() < 5 || scene.steps() < 1 || !(scene.dt() > 0.0) ||
      !(scene.memory_bytes() > 0.0) || !(scene.courant_limit() > 0.0))
    fail("derived", "nx/ny/steps/dt/memory out of range for a valid scene: " + text);
  run_a_little(scene);
  return 0;
}
