#include "framework/plugin/plugin_loader.hpp"

#include <dlfcn.h>

#include <exception>
#include <mutex>
#include <string>
#include <system_error>

#include "framework/core/error.hpp"

namespace xefg {

namespace {

using AbiFunction = int (*)();
using RegisterFunction = void (*)(Registries*);

// Handles of the loaded plugins, kept (never dlclose-d) for the process lifetime: factories and
// schemas registered by a plugin point into its code.
struct LoadedPlugins {
  std::recursive_mutex mutex;  // recursive: a plugin may load another while registering
  std::vector<std::filesystem::path> paths;
  std::vector<void*> handles;
};

LoadedPlugins& loaded() {
  static LoadedPlugins plugins;
  return plugins;
}

std::string dl_error() {
  const char* message = dlerror();
  return message != nullptr ? message : "unknown error";
}

const std::string entry_points_hint =
    "(is it an xefg plugin? it must export extern \"C\" int xefg_plugin_abi_version() and "
    "extern \"C\" void xefg_plugin_register(xefg::Registries*))";

}  // namespace

void load_plugin(const std::filesystem::path& lib, Registries& registries) {
  const std::string name = "plugin '" + lib.string() + "'";
  std::error_code ec;
  const auto status = std::filesystem::status(lib, ec);
  if (!std::filesystem::exists(status)) throw InputError(name + ": no such file");
  if (std::filesystem::is_directory(status)) throw InputError(name + " is a directory, not a shared library");

  // An absolute path, so that dlopen opens this file and does not search the library path.
  const std::filesystem::path absolute = std::filesystem::absolute(lib, ec);
  const std::string open_path = ec ? lib.string() : absolute.string();

  std::lock_guard lock(loaded().mutex);
  // The same library named twice (by --plugin and by a scene's plugins) is loaded once.
  const auto canonical = std::filesystem::weakly_canonical(absolute, ec);
  for (const auto& p : loaded().paths)
    if (std::filesystem::weakly_canonical(std::filesystem::absolute(p, ec), ec) == canonical) return;
  dlerror();  // clear a stale error
  void* handle = dlopen(open_path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) throw InputError(name + " could not be loaded: " + dl_error());

  dlerror();
  auto abi = reinterpret_cast<AbiFunction>(dlsym(handle, plugin_abi_symbol));
  if (abi == nullptr) {
    dlclose(handle);
    throw InputError(name + " has no entry point '" + plugin_abi_symbol + "' " + entry_points_hint);
  }
  auto register_function = reinterpret_cast<RegisterFunction>(dlsym(handle, plugin_register_symbol));
  if (register_function == nullptr) {
    dlclose(handle);
    throw InputError(name + " has no entry point '" + plugin_register_symbol + "' " + entry_points_hint);
  }
  const int version = abi();
  if (version != plugin_abi_version) {
    dlclose(handle);
    throw InputError(name + " was built for xefg plugin ABI " + std::to_string(version) + ", this xefg has ABI " +
                     std::to_string(plugin_abi_version) + "; rebuild the plugin against this xefg");
  }

  // From here on the library stays loaded, even if registering fails half-way: the registries
  // may already hold its entries.
  loaded().handles.push_back(handle);
  loaded().paths.push_back(lib);
  try {
    register_function(&registries);
  } catch (const std::exception& e) {
    throw InputError(name + " failed to register: " + e.what());
  } catch (...) {
    throw InputError(name + " failed to register: unknown exception");
  }
}

std::vector<std::filesystem::path> loaded_plugins() {
  std::lock_guard lock(loaded().mutex);
  return loaded().paths;
}

}  // namespace xefg
