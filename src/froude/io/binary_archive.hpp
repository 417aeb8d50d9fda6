// A binary archive for checkpoints: one list of fields serves both directions. A class lists its
// state once, in `template <class Ar> void checkpoint_state(Ar& ar) { ar(a, b, c); }`, and
// BinaryWriter (save) or BinaryReader (load) walks it. Supported: trivially copyable values (numbers,
// enums, Vec, std::array, plain structs; stored as their bytes, so a checkpoint is read back on the
// same kind of machine only), std::string, std::vector of any supported type (size first), and
// classes with checkpoint_state. Doubles are stored bit for bit.
#pragma once
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "froude/core/error.hpp"

namespace froude::io {

namespace archive_detail {
template <class T>
struct is_vector : std::false_type {};
template <class T, class A>
struct is_vector<std::vector<T, A>> : std::true_type {};
}  // namespace archive_detail

class BinaryWriter {
 public:
  template <class... T>
  void operator()(T&... v) {
    (put(v), ...);
  }
  const std::string& bytes() const { return buf_; }
  void raw(const void* p, std::size_t n) { buf_.append(static_cast<const char*>(p), n); }

 private:
  template <class T>
  void put(T& v) {
    using U = std::remove_const_t<T>;
    if constexpr (std::is_trivially_copyable_v<U>) {
      raw(&v, sizeof(U));
    } else if constexpr (std::is_same_v<U, std::string>) {
      const std::uint64_t n = v.size();
      raw(&n, sizeof n);
      raw(v.data(), v.size());
    } else if constexpr (archive_detail::is_vector<U>::value) {
      const std::uint64_t n = v.size();
      raw(&n, sizeof n);
      using E = typename U::value_type;
      if constexpr (std::is_trivially_copyable_v<E>) {
        if (n > 0) raw(v.data(), v.size() * sizeof(E));
      } else {
        for (auto& e : v) put(e);
      }
    } else {
      const_cast<U&>(v).checkpoint_state(*this);
    }
  }
  std::string buf_;
};

// Reads what BinaryWriter wrote, in the same order. A short or corrupt buffer throws froude::Error.
class BinaryReader {
 public:
  explicit BinaryReader(std::string_view bytes) : data_(bytes) {}
  template <class... T>
  void operator()(T&... v) {
    (get(v), ...);
  }
  void raw(void* p, std::size_t n) {
    if (n > data_.size() - pos_) throw Error("checkpoint: the file ends early (truncated or corrupt)");
    if (n > 0) std::memcpy(p, data_.data() + pos_, n);
    pos_ += n;
  }
  bool at_end() const { return pos_ == data_.size(); }

 private:
  std::uint64_t count(std::size_t element_size) {
    std::uint64_t n = 0;
    raw(&n, sizeof n);
    if (element_size > 0 && n > (data_.size() - pos_) / element_size)
      throw Error("checkpoint: an array is longer than the file (corrupt)");
    return n;
  }
  template <class T>
  void get(T& v) {
    if constexpr (std::is_trivially_copyable_v<T>) {
      raw(&v, sizeof(T));
    } else if constexpr (std::is_same_v<T, std::string>) {
      v.resize(count(1));
      raw(v.data(), v.size());
    } else if constexpr (archive_detail::is_vector<T>::value) {
      using E = typename T::value_type;
      if constexpr (std::is_trivially_copyable_v<E>) {
        v.resize(count(sizeof(E)));
        if (!v.empty()) raw(v.data(), v.size() * sizeof(E));
      } else {
        v.resize(count(1));
        for (auto& e : v) get(e);
      }
    } else {
      v.checkpoint_state(*this);
    }
  }
  std::string_view data_;
  std::size_t pos_ = 0;
};

}  // namespace froude::io
