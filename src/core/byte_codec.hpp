#pragma once
/// \file byte_codec.hpp
/// A minimal binary encoding for checkpoints: values appended as their bytes (this machine's byte
/// order; a checkpoint is read back by the build that wrote it), sizes as 64-bit counts. The reader
/// checks every length against what is left and throws InputError (naming the source) on a
/// truncated or malformed buffer, so a damaged file is refused instead of read past its end.
///
/// Example:
///   ByteWriter w;
///   w.put(42).put_vector(std::vector<double>{1, 2});
///   ByteReader r(w.bytes(), "state.bin");
///   int n = r.get<int>();
///   std::vector<double> v = r.get_vector<double>();

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "src/core/input_error.hpp"

namespace heddle {

class ByteWriter {
 public:
  template <class T>
  ByteWriter& put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    const char* p = reinterpret_cast<const char*>(&value);
    bytes_.append(p, sizeof(T));
    return *this;
  }
  template <class T>
  ByteWriter& put_vector(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    put<std::uint64_t>(v.size());
    bytes_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
    return *this;
  }
  ByteWriter& put_string(const std::string& s) {
    put<std::uint64_t>(s.size());
    bytes_.append(s);
    return *this;
  }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

class ByteReader {
 public:
  ByteReader(const std::string& bytes, std::string source) : bytes_(bytes), source_(std::move(source)) {}

  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T));
    T value;
    std::memcpy(&value, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  template <class T>
  std::vector<T> get_vector() {
    const std::uint64_t n = get<std::uint64_t>();
    if (n > (bytes_.size() - at_) / sizeof(T)) fail("a vector longer than the file");
    std::vector<T> v(n);
    if (n > 0) std::memcpy(v.data(), bytes_.data() + at_, n * sizeof(T));  // an empty v.data() may be null
    at_ += n * sizeof(T);
    return v;
  }
  std::string get_string() {
    const std::uint64_t n = get<std::uint64_t>();
    need(n);
    std::string s = bytes_.substr(at_, n);
    at_ += n;
    return s;
  }
  /// A count of items of at least `item_bytes` each, checked against what is left.
  std::uint64_t get_count(std::size_t item_bytes) {
    const std::uint64_t n = get<std::uint64_t>();
    if (item_bytes > 0 && n > (bytes_.size() - at_) / item_bytes) fail("a count larger than the file");
    return n;
  }
  bool at_end() const { return at_ == bytes_.size(); }
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(source_, 0, "checkpoint", what + " (byte " + std::to_string(at_) + ")");
  }

 private:
  void need(std::uint64_t n) const {
    if (n > bytes_.size() - at_) fail("truncated");
  }
  const std::string& bytes_;
  std::string source_;
  std::size_t at_ = 0;
};

}  // namespace heddle
