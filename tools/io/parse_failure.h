// Internal to tools/io: readers throw ParseFailure deep inside a parser; the
// public read_* functions catch it and return a Result (no exception leaves io).
#pragma once
#include <stdexcept>
#include <string>

namespace hexgap::io {

class ParseFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads a whole file into memory; throws ParseFailure naming the file.
std::string read_file_bytes(const std::string& path);

// Lower-case extension with the dot ("mesh.VTK" -> ".vtk"), "" when none.
std::string extension_of(const std::string& path);

}  // namespace hexgap::io
