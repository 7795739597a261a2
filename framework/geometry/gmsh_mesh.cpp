#include "framework/geometry/gmsh_mesh.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <mutex>
#include <string>
#include <system_error>

#include "framework/core/error.hpp"
#include "framework/geometry/gmsh_module.hpp"

namespace xefg {

const GmshModule& gmsh_module() {
  static std::once_flag once;
  static const GmshModule* module = nullptr;
  static std::string failure;
  std::call_once(once, [] {
    // The module sits next to this library (the build tree's lib/ and the installed libdir).
    Dl_info self{};
    std::filesystem::path path = "libxefg_gmsh.so";
    if (dladdr(reinterpret_cast<void*>(&gmsh_module), &self) != 0 && self.dli_fname) {
      std::error_code ec;  // dli_fname may be relative (a relative LD_LIBRARY_PATH entry)
      const auto library = std::filesystem::canonical(self.dli_fname, ec);
      path = (ec ? std::filesystem::path(self.dli_fname) : library).parent_path() / path;
    }
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* why = dlerror();
      failure = path.string() + ": " + (why ? why : "not loadable");
      return;
    }
    using Entry = const GmshModule* (*)();
    const auto entry = reinterpret_cast<Entry>(dlsym(handle, "xefg_gmsh_module"));
    if (!entry) {
      failure = path.string() + " has no entry xefg_gmsh_module";
      return;
    }
    module = entry();
    if (!module) failure = path.string() + ": xefg_gmsh_module returned no table";
  });
  if (!module) throw Error("the Gmsh module cannot be loaded (" + failure + "); it is built with xefg");
  return *module;
}

template <int dim>
Mesh<dim> gmsh_mesh(const GmshOptions& options, CellType wanted) {
  const GmshModule& module = gmsh_module();
  if constexpr (dim == 2)
    return module.mesh_2d(options, wanted);
  else
    return module.mesh_3d(options, wanted);
}

template Mesh<2> gmsh_mesh<2>(const GmshOptions&, CellType);
template Mesh<3> gmsh_mesh<3>(const GmshOptions&, CellType);

}  // namespace xefg
