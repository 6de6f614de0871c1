// Appending numbers to an output buffer: shortest round-trip representation
// for doubles (std::to_chars), so a written mesh reads back bit-identical.
#pragma once
#include <charconv>
#include <string>

namespace hexgap::io {

inline void put(std::string& out, double v) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}
inline void put(std::string& out, long long v) {
  char buf[24];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}
inline void put(std::string& out, int v) { put(out, static_cast<long long>(v)); }
inline void put(std::string& out, const char* s) { out += s; }
inline void put(std::string& out, const std::string& s) { out += s; }
inline void put(std::string& out, char c) { out += c; }

template <class... Args>
void line(std::string& out, const Args&... args) {
  bool first = true;
  ((first ? (void)(first = false) : (void)(out += ' '), put(out, args)), ...);
  out += '\n';
}

}  // namespace hexgap::io
