// The binary encodings of VTK XML files (.vtu): a DataArray in format
// "binary" (base64 in the element, optionally zlib-compressed in blocks) or
// "appended" (at an offset in <AppendedData>, raw or base64), with UInt32
// or UInt64 headers, either byte order. Every size is checked against the
// bytes present before anything is allocated; failures throw ParseFailure.
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace hexgap::io {

// The <VTKFile> attributes and the appended block that every array shares.
struct VtuLayout {
  int header_bytes = 4;  // header_type UInt32 (default) or UInt64
  bool big_endian = false;
  bool compressed = false;  // compressor="vtkZLibDataCompressor"
  bool has_appended = false;
  bool appended_base64 = false;
  std::size_t appended_at = 0;  // first byte after the '_' that opens the appended data
};
VtuLayout vtu_layout(const std::string& xml);

// The values of one DataArray whose start tag is `head` (its text between
// '<' and '>') and whose element content is `content`, as doubles (integer
// types up to 2^53 exactly). Only for format "binary" or "appended".
std::vector<double> vtu_binary_values(const std::string& xml, const VtuLayout& layout, std::string_view head,
                                      std::string_view content, const std::string& name);

// One array as VTK stores it with headers of `header_bytes` (4: UInt32, 8:
// UInt64; the sizes must fit), little endian (as on every machine hexgap
// builds for): `header` is the byte count, or with zlib the
// block table (block count, block size, last block's size, each block's
// compressed size; blocks of kVtuZlibBlock bytes); `payload` is the data, or
// the compressed blocks one after another.
constexpr std::size_t kVtuZlibBlock = 32768;
struct VtuArrayBytes {
  std::string header, payload;
};
VtuArrayBytes vtu_array_bytes(const void* data, std::size_t bytes, bool zlib, int header_bytes);

// Base64 of `bytes`, with '=' padding.
std::string encode_base64(std::string_view bytes);

// The content of a DataArray in format "binary": base64 of header and
// payload together, or, compressed, each on its own (the way VTK writes it
// and meshio expects it).
std::string vtu_inline_binary(const VtuArrayBytes& array, bool zlib);

}  // namespace hexgap::io
