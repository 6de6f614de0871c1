// Bounds-checked reading of binary numbers from a byte buffer (tools/io only).
#pragma once
#include <cstdint>
#include <cstring>
#include <string>

#include "tools/io/parse_failure.h"

namespace hexgap::io {

class BinaryCursor {
 public:
  BinaryCursor(std::string path, const std::string& data, std::size_t pos, bool big_endian)
      : path_(std::move(path)), data_(data), pos_(pos), big_(big_endian) {}
  template <class T>
  T read(const char* what) {
    if (pos_ + sizeof(T) > data_.size())
      throw ParseFailure(path_ + ": byte offset " + std::to_string(pos_) + ": unexpected end of file reading " + what);
    unsigned char b[sizeof(T)];
    std::memcpy(b, data_.data() + pos_, sizeof(T));
    if (big_)
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
    T v;
    std::memcpy(&v, b, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  std::size_t offset() const { return pos_; }
  std::size_t remaining() const { return data_.size() - pos_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  const std::string& data_;
  std::size_t pos_;
  bool big_;
};

}  // namespace hexgap::io
