// Raw binary records, the layer under the checkpoint format (framework/io/checkpoint.hpp):
// values and arrays of trivially copyable types in native byte order (read back on the
// machine kind that wrote it), strings and vectors with a 64-bit length in front, and the
// FNV-1a 64 hash. A checkpoint is untrusted input on a restart: CheckpointReader bounds every
// length by the bytes that remain and throws InputError
// "restart: <file>: corrupt checkpoint (<why>)" (exit 2) on any inconsistency.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <ostream>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "framework/core/error.hpp"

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

/// Verified bytes of a checkpoint (a section of it), read front to back. Every read is bounded by the bytes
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
  /// Bytes read so far.
  [[nodiscard]] std::size_t position() const { return at_; }
  /// n bytes further on, bounded by the bytes that remain.
  void skip(std::uint64_t n, const char* what) {
    if (n > remaining()) too_long(what, n, 1);
    at_ += static_cast<std::size_t>(n);
  }
  /// The bytes [offset, offset + n) of those read so far (a record skipped over).
  [[nodiscard]] std::string_view read_bytes(std::size_t offset, std::size_t n) const {
    return std::string_view(payload_).substr(offset, std::min(n, at_ - std::min(offset, at_)));
  }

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

}  // namespace xefg::binary
