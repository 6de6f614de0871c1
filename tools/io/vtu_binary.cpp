#include "tools/io/vtu_binary.h"

#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <new>

#include "tools/io/parse_failure.h"

namespace hexgap::io {
namespace {

// The value of attribute `attr` in a start tag, "" when absent; at most 40
// characters, control characters as '?' (it may end up in a message).
std::string attribute(std::string_view head, const std::string& attr) {
  const std::string key = " " + attr + "=\"";
  std::size_t a = head.find(key);
  if (a == std::string_view::npos) return "";
  a += key.size();
  const std::size_t end = head.find('"', a);
  if (end == std::string_view::npos) return "";
  std::string value(head.substr(a, std::min<std::size_t>(end - a, 40)));
  for (char& c : value)
    if (static_cast<unsigned char>(c) < 32) c = '?';
  return value;
}

int base64_digit(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+') return 62;
  if (c == '/') return 63;
  return -1;
}

// Base64 by groups of four characters, each complete in itself (a '='
// ends only its group), so streams encoded one after another, as VTK and
// meshio write a header and its data, decode to their concatenation.
// Whitespace is skipped; stops once `limit` bytes are out.
std::string decode_base64(std::string_view text, const std::string& name, std::size_t limit = SIZE_MAX) {
  std::string out;
  int group[4], n = 0, pad = 0;
  for (char c : text) {
    if (out.size() >= limit) break;
    if (c == ' ' || c == '\n' || c == '\r' || c == '\t') continue;
    if (c == '=') {
      if (n < 2) throw ParseFailure("DataArray '" + name + "': misplaced '=' in its base64 data");
      group[n++] = 0;
      ++pad;
    } else {
      const int d = base64_digit(c);
      if (d < 0 || pad > 0) throw ParseFailure("DataArray '" + name + "': a character that is not base64 in its data");
      group[n++] = d;
    }
    if (n == 4) {
      const unsigned v =
          (unsigned(group[0]) << 18) | (unsigned(group[1]) << 12) | (unsigned(group[2]) << 6) | unsigned(group[3]);
      out += static_cast<char>((v >> 16) & 0xff);
      if (pad < 2) out += static_cast<char>((v >> 8) & 0xff);
      if (pad < 1) out += static_cast<char>(v & 0xff);
      n = 0;
      pad = 0;
    }
  }
  if (n != 0 && out.size() < limit) throw ParseFailure("DataArray '" + name + "': its base64 data is truncated");
  return out;
}

std::uint64_t read_unsigned(const std::string& bytes, std::size_t at, int size, bool big_endian) {
  std::uint64_t v = 0;
  for (int k = 0; k < size; ++k) {
    const auto byte = static_cast<unsigned char>(bytes[at + (big_endian ? k : size - 1 - k)]);
    v = (v << 8) | byte;
  }
  return v;
}

struct Scalar {
  int size;
  bool is_float, is_signed;
};
Scalar scalar_of(const std::string& type, const std::string& name) {
  static const struct {
    const char* name;
    Scalar s;
  } kTypes[] = {{"Float32", {4, true, true}}, {"Float64", {8, true, true}},  {"Int8", {1, false, true}},
                {"UInt8", {1, false, false}}, {"Int16", {2, false, true}},   {"UInt16", {2, false, false}},
                {"Int32", {4, false, true}},  {"UInt32", {4, false, false}}, {"Int64", {8, false, true}},
                {"UInt64", {8, false, false}}};
  for (const auto& t : kTypes)
    if (type == t.name) return t.s;
  throw ParseFailure("DataArray '" + name + "' has an unknown type '" + type + "'");
}

// The array's raw bytes: `encoded` starts with its header (a byte count, or
// for compressed data the block table), then its data. `decode(n)` gives
// the first n bytes of the (decoded) stream.
template <class Decode>
std::string array_bytes(const VtuLayout& L, const std::string& name, Decode decode) {
  const int h = L.header_bytes;
  auto need = [&](const std::string& got, std::size_t n) {
    if (got.size() < n) throw ParseFailure("DataArray '" + name + "': its binary data is truncated");
  };
  if (!L.compressed) {
    std::string head = decode(static_cast<std::size_t>(h));
    need(head, h);
    const std::uint64_t n = read_unsigned(head, 0, h, L.big_endian);
    if (n > (std::uint64_t(1) << 40)) throw ParseFailure("DataArray '" + name + "': an impossible byte count");
    std::string all = decode(static_cast<std::size_t>(h + n));
    need(all, h + n);
    return all.substr(h, n);
  }
  std::string first = decode(static_cast<std::size_t>(3 * h));
  need(first, 3 * h);
  const std::uint64_t blocks = read_unsigned(first, 0, h, L.big_endian);
  const std::uint64_t block_size = read_unsigned(first, h, h, L.big_endian);
  const std::uint64_t last_size = read_unsigned(first, 2 * h, h, L.big_endian);
  if (blocks > (std::uint64_t(1) << 24) || block_size > (std::uint64_t(1) << 32) || last_size > block_size)
    throw ParseFailure("DataArray '" + name + "': an impossible compression header");
  const std::size_t table = static_cast<std::size_t>((3 + blocks) * h);
  std::string head = decode(table);
  need(head, table);
  std::uint64_t compressed_total = 0;
  for (std::uint64_t b = 0; b < blocks; ++b)
    compressed_total += read_unsigned(head, static_cast<std::size_t>((3 + b) * h), h, L.big_endian);
  if (compressed_total > (std::uint64_t(1) << 40)) throw ParseFailure("DataArray '" + name + "': impossible sizes");
  std::string all = decode(static_cast<std::size_t>(table + compressed_total));
  need(all, table + compressed_total);
  std::string out;
  std::size_t at = table;
  for (std::uint64_t b = 0; b < blocks; ++b) {
    const auto in = static_cast<uLong>(read_unsigned(head, static_cast<std::size_t>((3 + b) * h), h, L.big_endian));
    uLongf size = static_cast<uLongf>(b + 1 == blocks && last_size != 0 ? last_size : block_size);
    // zlib inflates at most about 1032 times (fuzz finding: a header asking
    // for gigabytes per block of a few compressed bytes).
    if (size > 1032 * static_cast<std::uint64_t>(in) + 1024)
      throw ParseFailure("DataArray '" + name + "': block " + std::to_string(b) + " cannot inflate to its stated size");
    std::string block(size, '\0');
    if (uncompress(reinterpret_cast<Bytef*>(block.data()), &size, reinterpret_cast<const Bytef*>(all.data() + at),
                   in) != Z_OK)
      throw ParseFailure("DataArray '" + name + "': block " + std::to_string(b) + " does not inflate (zlib)");
    out.append(block.data(), size);
    at += in;
  }
  return out;
}

}  // namespace

VtuLayout vtu_layout(const std::string& xml) {
  VtuLayout L;
  const std::size_t file = xml.find("<VTKFile");
  const std::size_t file_end = xml.find('>', file);
  if (file == std::string::npos || file_end == std::string::npos) throw ParseFailure("no <VTKFile> element");
  const std::string_view head(xml.data() + file, file_end - file);
  const std::string header = attribute(head, "header_type"), order = attribute(head, "byte_order"),
                    compressor = attribute(head, "compressor");
  if (header == "UInt64")
    L.header_bytes = 8;
  else if (!header.empty() && header != "UInt32")
    throw ParseFailure("<VTKFile> has an unknown header_type '" + header + "'");
  L.big_endian = order == "BigEndian";
  if (!compressor.empty() && compressor != "vtkZLibDataCompressor")
    throw ParseFailure("compressor '" + compressor + "' is not supported (vtkZLibDataCompressor is)");
  L.compressed = !compressor.empty();
  const std::size_t appended = xml.find("<AppendedData");
  if (appended != std::string::npos) {
    const std::size_t close = xml.find('>', appended);
    const std::size_t underscore = close == std::string::npos ? close : xml.find('_', close);
    if (underscore == std::string::npos) throw ParseFailure("<AppendedData> has no '_' before its data");
    const std::string encoding = attribute(std::string_view(xml.data() + appended, close - appended), "encoding");
    if (encoding != "raw" && encoding != "base64")
      throw ParseFailure("<AppendedData> has an unknown encoding '" + encoding + "'");
    L.has_appended = true;
    L.appended_base64 = encoding == "base64";
    L.appended_at = underscore + 1;
  }
  return L;
}

std::vector<double> vtu_binary_values(const std::string& xml, const VtuLayout& L, std::string_view head,
                                      std::string_view content, const std::string& name) {
  const std::string format = attribute(head, "format");
  const Scalar s = scalar_of(attribute(head, "type"), name);
  std::string bytes;
  if (format == "binary") {
    bytes = array_bytes(L, name, [&](std::size_t n) { return decode_base64(content, name, n); });
  } else if (format == "appended") {
    if (!L.has_appended) throw ParseFailure("DataArray '" + name + "' is appended but there is no <AppendedData>");
    long long offset = -1;
    try {
      offset = std::stoll(attribute(head, "offset"));
    } catch (const std::exception&) {}
    if (offset < 0 || L.appended_at + static_cast<std::size_t>(offset) > xml.size())
      throw ParseFailure("DataArray '" + name + "' has no valid offset into <AppendedData>");
    const std::string_view rest(xml.data() + L.appended_at + offset, xml.size() - L.appended_at - offset);
    if (L.appended_base64)
      bytes = array_bytes(L, name, [&](std::size_t n) { return decode_base64(rest, name, n); });
    else
      bytes = array_bytes(L, name, [&](std::size_t n) { return std::string(rest.substr(0, n)); });
  } else {
    throw ParseFailure("DataArray '" + name + "' has an unknown format '" + format + "'");
  }
  if (bytes.size() % static_cast<std::size_t>(s.size) != 0)
    throw ParseFailure("DataArray '" + name + "': its byte count is not a multiple of its type's size");
  std::vector<double> values(bytes.size() / s.size);
  for (std::size_t i = 0; i < values.size(); ++i) {
    const std::uint64_t u = read_unsigned(bytes, i * s.size, s.size, L.big_endian);
    if (s.is_float && s.size == 4) {
      std::uint32_t w = static_cast<std::uint32_t>(u);
      float f;
      std::memcpy(&f, &w, 4);
      values[i] = f;
    } else if (s.is_float) {
      double d;
      std::memcpy(&d, &u, 8);
      values[i] = d;
    } else if (s.is_signed) {
      const int shift = 64 - 8 * s.size;
      values[i] = static_cast<double>(static_cast<std::int64_t>(u << shift) >> shift);
    } else {
      values[i] = static_cast<double>(u);
    }
  }
  return values;
}

VtuArrayBytes vtu_array_bytes(const void* data, std::size_t bytes, bool zlib, int header_bytes) {
  auto put_u64 = [header_bytes](std::string& out, std::uint64_t n) {
    for (int k = 0; k < header_bytes; ++k) out += static_cast<char>((n >> (8 * k)) & 0xff);
  };
  VtuArrayBytes a;
  const char* in = static_cast<const char*>(data);
  if (!zlib) {
    put_u64(a.header, bytes);
    a.payload.assign(in, bytes);
    return a;
  }
  const std::size_t blocks = (bytes + kVtuZlibBlock - 1) / kVtuZlibBlock;
  put_u64(a.header, blocks);
  put_u64(a.header, kVtuZlibBlock);
  put_u64(a.header, blocks == 0 ? 0 : bytes - (blocks - 1) * kVtuZlibBlock);
  std::string block;
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::size_t size = std::min(kVtuZlibBlock, bytes - b * kVtuZlibBlock);
    uLongf packed = compressBound(static_cast<uLong>(size));
    block.resize(packed);
    // compress2 fails only for lack of memory or a bad level; neither can be caused by the data.
    if (compress2(reinterpret_cast<Bytef*>(block.data()), &packed,
                  reinterpret_cast<const Bytef*>(in + b * kVtuZlibBlock), static_cast<uLong>(size),
                  Z_DEFAULT_COMPRESSION) != Z_OK)
      throw std::bad_alloc();
    put_u64(a.header, packed);
    a.payload.append(block.data(), packed);
  }
  return a;
}

std::string encode_base64(std::string_view raw) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((raw.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < raw.size(); i += 3) {
    const std::size_t left = raw.size() - i;
    const std::uint32_t b0 = static_cast<unsigned char>(raw[i]);
    const std::uint32_t b1 = left > 1 ? static_cast<unsigned char>(raw[i + 1]) : 0;
    const std::uint32_t b2 = left > 2 ? static_cast<unsigned char>(raw[i + 2]) : 0;
    const std::uint32_t w = (b0 << 16) | (b1 << 8) | b2;
    out += digits[(w >> 18) & 63];
    out += digits[(w >> 12) & 63];
    out += left > 1 ? digits[(w >> 6) & 63] : '=';
    out += left > 2 ? digits[w & 63] : '=';
  }
  return out;
}

std::string vtu_inline_binary(const VtuArrayBytes& array, bool zlib) {
  if (zlib) return encode_base64(array.header) + encode_base64(array.payload);
  return encode_base64(array.header + array.payload);
}

}  // namespace hexgap::io
