// Little binary buffers for checkpoints: values and arrays appended in order to a byte string,
// and read back in the same order with every read bounds-checked. Doubles travel as their bits,
// so what is read back is what was written, byte for byte.
#pragma once

#include <array>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace otm {

// A checkpoint that is truncated, corrupted or of another format.
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class BinaryWriter {
 public:
  template <class T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* bytes = reinterpret_cast<const char*>(&value);
    data_.append(bytes, sizeof(T));
  }
  template <class T>
  void put(const std::vector<T>& values) {
    static_assert(std::is_trivially_copyable_v<T>);
    put(static_cast<std::uint64_t>(values.size()));
    data_.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
  }
  template <class T, std::size_t K>
  void put(const std::array<std::vector<T>, K>& arrays) {
    for (const auto& a : arrays) put(a);
  }
  void put(const std::string& text) {
    put(static_cast<std::uint64_t>(text.size()));
    data_.append(text);
  }
  const std::string& bytes() const { return data_; }

 private:
  std::string data_;
};

class BinaryReader {
 public:
  BinaryReader(const char* data, std::size_t size, std::string what)
      : data_(data), size_(size), what_(std::move(what)) {}

  template <class T>
  void get(T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    std::memcpy(&value, take(sizeof(T)), sizeof(T));
  }
  template <class T>
  void get(std::vector<T>& values) {
    static_assert(std::is_trivially_copyable_v<T>);
    const std::size_t count = length(sizeof(T));
    values.resize(count);
    if (count > 0) std::memcpy(values.data(), take(count * sizeof(T)), count * sizeof(T));
  }
  template <class T, std::size_t K>
  void get(std::array<std::vector<T>, K>& arrays) {
    for (auto& a : arrays) get(a);
  }
  void get(std::string& text) {
    const std::size_t count = length(1);
    text.assign(take(count), count);
  }
  template <class T>
  T get() {
    T value{};
    get(value);
    return value;
  }
  bool finished() const { return position_ == size_; }
  std::size_t position() const { return position_; }

 private:
  const char* take(std::size_t bytes) {
    if (bytes > size_ - position_)
      throw CheckpointError(what_ + ": truncated (a field runs past the end of the data)");
    const char* at = data_ + position_;
    position_ += bytes;
    return at;
  }
  std::size_t length(std::size_t element_size) {
    std::uint64_t count = 0;
    get(count);
    if (count > (size_ - position_) / element_size)
      throw CheckpointError(what_ + ": an array is longer than the data that holds it");
    return static_cast<std::size_t>(count);
  }
  const char* data_;
  std::size_t size_, position_ = 0;
  std::string what_;
};

}  // namespace otm
