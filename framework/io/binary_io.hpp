// Raw binary records for checkpoints, which are untrusted input on a restart. A checkpoint
// file is a frame — magic (8 bytes), format version (uint32), payload length (uint64), FNV-1a 64
// checksum of the payload (uint64) — around a payload of values and arrays of trivially
// copyable types in native byte order (read back on the machine kind that wrote it), strings
// and vectors with a 64-bit length in front. The reader verifies the frame before anything is
// used, bounds every length by the bytes that remain, and throws InputError
// "restart: <file>: corrupt checkpoint (<why>)" (exit 2) on any inconsistency.
#pragma once

#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <ostream>
#include <sstream>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "framework/core/error.hpp"
#include "framework/io/atomic_file.hpp"

namespace xefg::binary {

/// Types written as their bytes: trivially copyable ones, and fixed-size Eigen vectors and
/// matrices (plain arrays of scalars, though Eigen does not declare them trivially copyable).
template <class T>
concept Plain = std::is_trivially_copyable_v<T> || requires {
  requires T::SizeAtCompileTime >
  0;
  requires std::is_trivially_copyable_v<typename T::Scalar>;
  requires sizeof(T) == T::SizeAtCompileTime * sizeof(typename T::Scalar);
};

template <class T>
void put(std::ostream& out, const T& value) {
  static_assert(Plain<T>);
  out.write(reinterpret_cast<const char*>(&value), sizeof(T));
}
template <class T>
void put_array(std::ostream& out, const T* data, std::size_t n) {
  static_assert(Plain<T>);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(n * sizeof(T)));
}
template <class T>
void put_vector(std::ostream& out, const std::vector<T>& v) {
  put(out, static_cast<std::uint64_t>(v.size()));
  put_array(out, v.data(), v.size());
}
inline void put_string(std::ostream& out, const std::string& s) {
  put(out, static_cast<std::uint64_t>(s.size()));
  out.write(s.data(), static_cast<std::streamsize>(s.size()));
}

/// FNV-1a, 64 bits (Fowler, Noll, Vo): the payload checksum, which catches flipped bytes.
inline std::uint64_t fnv1a_64(std::string_view bytes) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (const char c : bytes) hash = (hash ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
  return hash;
}

/// Which checkpoint a file must be: its magic, the format version this build writes and reads,
/// and what it is a checkpoint of (for messages).
struct CheckpointFormat {
  std::array<char, 8> magic;
  std::uint32_t version;
  std::string_view what;  ///< "an SPH run", "a forming run"
};

/// The frame around a payload: magic, version, length, checksum.
inline constexpr std::size_t frame_bytes = 8 + sizeof(std::uint32_t) + 2 * sizeof(std::uint64_t);

/// Writes path atomically: the frame of `format` around the payload that `payload` writes.
inline void write_checkpoint_file(const std::filesystem::path& path, const CheckpointFormat& format,
                                  const std::function<void(std::ostream&)>& payload) {
  std::ostringstream buffer(std::ios::binary);
  payload(buffer);
  const std::string bytes = std::move(buffer).str();
  write_file_atomically(path, [&](std::ostream& out) {
    out.write(format.magic.data(), static_cast<std::streamsize>(format.magic.size()));
    put(out, format.version);
    put(out, static_cast<std::uint64_t>(bytes.size()));
    put(out, fnv1a_64(bytes));
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  });
}

/// The verified payload of a checkpoint, read front to back. Every read is bounded by the bytes
/// that remain; a short record, a length beyond the end or a failed check throws InputError
/// "restart: <file>: corrupt checkpoint (<why>)".
class CheckpointReader {
 public:
  CheckpointReader(std::filesystem::path file, std::string payload)
      : file_(std::move(file)), payload_(std::move(payload)) {}

  [[noreturn]] [[gnu::noinline]] void corrupt(const std::string& why) const {
    throw InputError("restart: " + file_.string() + ": corrupt checkpoint (" + why + ")");
  }
  /// For checks outside loops (the message is built either way); in a loop: if (!ok) corrupt(...).
  void require(bool ok, const std::string& why) const {
    if (!ok) corrupt(why);
  }
  [[nodiscard]] std::size_t remaining() const { return payload_.size() - at_; }
  [[nodiscard]] const std::filesystem::path& file() const { return file_; }

  template <class T>
  T get(const char* what) {
    static_assert(Plain<T>);
    if (remaining() < sizeof(T)) past_end(what);
    T value;
    std::memcpy(static_cast<void*>(&value), payload_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  template <class T>
  void get(T& value, const char* what) {
    value = get<T>(what);
  }
  /// n entries; n is bounded by the bytes that remain before anything is allocated.
  template <class T>
  std::vector<T> get_array(std::uint64_t n, const char* what) {
    static_assert(Plain<T>);
    if (n > remaining() / sizeof(T)) too_long(what, n, sizeof(T));
    std::vector<T> data(static_cast<std::size_t>(n));
    if (n > 0) std::memcpy(static_cast<void*>(data.data()), payload_.data() + at_, n * sizeof(T));
    at_ += static_cast<std::size_t>(n) * sizeof(T);
    return data;
  }
  /// A vector put_vector wrote (its length, then the entries).
  template <class T>
  std::vector<T> get_vector(const char* what) {
    return get_array<T>(get<std::uint64_t>(what), what);
  }
  /// A length that counts records of at least min_bytes each, bounded by the bytes that remain.
  std::uint64_t get_count(std::size_t min_bytes, const char* what) {
    const auto n = get<std::uint64_t>(what);
    if (n > remaining() / min_bytes)
      corrupt(std::string(what) + ": a count of " + std::to_string(n) + " exceeds what the " +
              std::to_string(remaining()) + " remaining bytes can hold");
    return n;
  }
  std::string get_string(const char* what) {
    const auto chars = get_vector<char>(what);
    return {chars.begin(), chars.end()};
  }
  /// The payload must be used up: trailing bytes mean another layout.
  void expect_end() const { require(remaining() == 0, std::to_string(remaining()) + " bytes after the last record"); }

 private:
  [[noreturn]] [[gnu::noinline]] void past_end(const char* what) const {
    corrupt(std::string(what) + " lies past the end of the payload");
  }
  [[noreturn]] [[gnu::noinline]] void too_long(const char* what, std::uint64_t n, std::size_t entry_bytes) const {
    corrupt(std::string(what) + ": " + std::to_string(n) + " entries of " + std::to_string(entry_bytes) +
            " bytes, but only " + std::to_string(remaining()) + " bytes remain");
  }

  std::filesystem::path file_;
  std::string payload_;
  std::size_t at_ = 0;
};

/// Opens path and verifies its frame against `format` before anything of the payload is used:
/// InputError "restart: no checkpoint <file> (<missing_hint>)" when it is missing, one naming
/// the file when its magic or version is another, "corrupt checkpoint" when its length or
/// checksum does not match.
inline CheckpointReader read_checkpoint_file(const std::filesystem::path& path, const CheckpointFormat& format,
                                             const std::string& missing_hint) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("restart: no checkpoint " + path.string() + " (" + missing_hint + ")");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CheckpointReader frame(path, bytes.substr(0, frame_bytes));
  if (bytes.size() < format.magic.size() || std::memcmp(bytes.data(), format.magic.data(), format.magic.size()) != 0)
    throw InputError("restart: " + path.string() + " is not the checkpoint of " + std::string(format.what));
  frame.get_array<char>(format.magic.size(), "the magic");
  const auto version = frame.get<std::uint32_t>("the format version");
  if (version != format.version)
    throw InputError("restart: " + path.string() + " is a checkpoint of format version " + std::to_string(version) +
                     "; this xefg reads version " + std::to_string(format.version) + " (run it again)");
  const auto length = frame.get<std::uint64_t>("the payload length");
  const auto checksum = frame.get<std::uint64_t>("the checksum");
  frame.require(length == bytes.size() - frame_bytes, "the payload is " + std::to_string(bytes.size() - frame_bytes) +
                                                          " bytes, the header says " + std::to_string(length) +
                                                          ": truncated or extended");
  std::string payload = bytes.substr(frame_bytes);
  frame.require(fnv1a_64(payload) == checksum, "the checksum does not match the contents");
  return {path, std::move(payload)};
}

}  // namespace xefg::binary
