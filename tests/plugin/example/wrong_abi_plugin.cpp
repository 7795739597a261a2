// A plugin built for another plugin ABI: loading it must fail before registration is called.
namespace xefg {
struct Registries;
}
extern "C" int xefg_plugin_abi_version() {
  return 99;
}
extern "C" void xefg_plugin_register(xefg::Registries*) {}
