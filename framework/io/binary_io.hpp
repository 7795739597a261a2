// Raw binary records for checkpoints: values and arrays of trivially copyable types in native
// byte order (a checkpoint is read back on the machine kind that wrote it), strings and
// vectors with a 64-bit length in front. Readers leave the stream failed on a short file; the
// caller checks it once and names the file.
#pragma once

#include <cstdint>
#include <istream>
#include <ostream>
#include <string>
#include <type_traits>
#include <vector>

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

template <class T>
void get(std::istream& in, T& value) {
  static_assert(Plain<T>);
  in.read(reinterpret_cast<char*>(&value), sizeof(T));
}
template <class T>
void get_array(std::istream& in, std::vector<T>& data, std::size_t n) {
  data.resize(n);
  in.read(reinterpret_cast<char*>(data.data()), static_cast<std::streamsize>(n * sizeof(T)));
}
/// The longest vector or string a reader accepts (a guard against a corrupt length).
inline constexpr std::uint64_t max_record_length = std::uint64_t{1} << 36;
template <class T>
void get_vector(std::istream& in, std::vector<T>& v) {
  std::uint64_t n = 0;
  get(in, n);
  if (!in || n > max_record_length / sizeof(T)) {
    in.setstate(std::ios::failbit);
    return;
  }
  get_array(in, v, static_cast<std::size_t>(n));
}
inline void get_string(std::istream& in, std::string& s) {
  std::uint64_t n = 0;
  get(in, n);
  if (!in || n > max_record_length) {
    in.setstate(std::ios::failbit);
    return;
  }
  s.resize(static_cast<std::size_t>(n));
  in.read(s.data(), static_cast<std::streamsize>(n));
}

}  // namespace xefg::binary
