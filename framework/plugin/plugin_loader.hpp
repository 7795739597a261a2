// Loads out-of-tree plugins: shared libraries that export the two extern "C" entry points below,
// opened with dlopen(RTLD_NOW | RTLD_LOCAL) after an ABI-version check.
// Invariants: a loaded library stays loaded for the life of the process (registries hold its
// factories and schemas); every failure is an InputError naming the library, never a crash.
#pragma once

#include <filesystem>
#include <vector>

#include "framework/core/abi_version.hpp"  // generated (framework/core/abi_version.hpp.in)

namespace xefg {

struct Registries;  // framework/plugin/registries.hpp

/// Bumped whenever the Registries layout, an interface a plugin implements or the layout of a
/// class a plugin uses changes (2: Assembler keeps scatter offsets).
constexpr int plugin_abi_version = XEFG_ABI_VERSION;

/// Names of the entry points a plugin exports.
inline constexpr const char* plugin_abi_symbol = "xefg_plugin_abi_version";
inline constexpr const char* plugin_register_symbol = "xefg_plugin_register";

/// Opens lib, checks xefg_plugin_abi_version() == plugin_abi_version, then calls
/// xefg_plugin_register(&registries). InputError on a missing file, a dlopen failure (with
/// dlerror()), a missing entry point, an ABI mismatch, or an exception thrown while registering.
void load_plugin(const std::filesystem::path& lib, Registries& registries);

/// The libraries loaded so far, as given to load_plugin (for summary.json).
std::vector<std::filesystem::path> loaded_plugins();

}  // namespace xefg

// A plugin defines these two functions (and nothing else needs to be exported):
//   extern "C" int xefg_plugin_abi_version() { return xefg::plugin_abi_version; }
//   extern "C" void xefg_plugin_register(xefg::Registries* registries) { ... }
extern "C" int xefg_plugin_abi_version();
extern "C" void xefg_plugin_register(xefg::Registries* registries);
