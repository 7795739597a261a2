#include "framework/io/json_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <ostream>
#include <string>
#include <system_error>

#include "framework/core/error.hpp"
#include "framework/io/atomic_file.hpp"

namespace xefg {

void write_json(const std::filesystem::path& path, const nlohmann::json& value) {
  // Serialise first: a failure then cannot even start the file (nlohmann already prints
  // non-finite numbers as null).
  const std::string text = value.dump(2, ' ', /*ensure_ascii=*/false, nlohmann::json::error_handler_t::replace);
  write_file_atomically(path, [&](std::ostream& out) { out << text << '\n'; });
}

nlohmann::json read_json(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw Error("cannot read JSON file '" + path.string() + "': it is a directory");
  }
  errno = 0;
  std::ifstream in(path, std::ios::in | std::ios::binary);
  if (!in) {
    const int saved_errno = errno;
    throw Error("cannot read JSON file '" + path.string() +
                "': " + (saved_errno != 0 ? std::strerror(saved_errno) : "cannot open"));
  }
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw Error("invalid JSON in '" + path.string() + "': " + e.what());
  }
}

}  // namespace xefg
