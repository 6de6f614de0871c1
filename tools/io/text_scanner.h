// A strict whitespace tokenizer over a whole file in memory, tracking line
// numbers so that every error names "FILE:LINE". Numbers must be complete
// tokens; reals must be finite; indices must be in range. Every failure throws
// ParseFailure (caught at the io boundary).
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "tools/io/parse_failure.h"

namespace hexgap::io {

class TextScanner {
 public:
  TextScanner(std::string path, std::string_view text, char comment = '#');

  // True when only whitespace and comments remain.
  bool at_end();
  // Next token (throws "unexpected end of file" when none).
  std::string_view token(const char* what);
  // Next token without consuming it ("" at end).
  std::string_view peek();
  double real(const char* what);
  // A vertex coordinate: real(), or any number strtod reads (nan, inf) while
  // a NonFiniteCoordinates scope allows it (the validator judges them).
  double coordinate(const char* what);
  long long integer(const char* what);
  // An integer in [min, max], else a clear error naming `what`.
  long long integer_in(const char* what, long long min, long long max);
  // Tokens of the rest of the current line (for line-oriented formats).
  std::vector<std::string_view> rest_of_line();
  // Next non-empty line split into tokens; false at end of file.
  bool next_line(std::vector<std::string_view>& tokens);
  void expect(std::string_view keyword);
  // Moves forward to byte `offset` (past a binary block read elsewhere),
  // counting the newline bytes on the way as lines.
  void seek(std::size_t offset);

  int line() const { return line_; }
  std::size_t offset() const { return pos_; }
  std::size_t remaining_bytes() const { return text_.size() - pos_; }
  const std::string& path() const { return path_; }
  [[noreturn]] void fail(const std::string& message) const;
  // Fails unless `count` entries of at least `min_bytes_each` fit in the rest of the file.
  void check_count_fits(long long count, std::size_t min_bytes_each, const char* what) const;

 private:
  void skip_space_and_comments();
  std::string path_;
  std::string_view text_;
  std::size_t pos_ = 0;
  int line_ = 1;
  char comment_;
};

// While one lives (on this thread), TextScanner::coordinate accepts
// non-finite values: a validator reads a mesh with a NaN vertex and calls it
// invalid, where a mesher refuses it as unreadable input.
class NonFiniteCoordinates {
 public:
  explicit NonFiniteCoordinates(bool allow);
  ~NonFiniteCoordinates();
  NonFiniteCoordinates(const NonFiniteCoordinates&) = delete;
  NonFiniteCoordinates& operator=(const NonFiniteCoordinates&) = delete;

 private:
  bool previous_;
};

// Whether a NonFiniteCoordinates scope allows them on this thread (for the
// binary readers).
bool non_finite_coordinates_allowed();

// Parses a complete token as a finite double / integer; false when it is not one.
bool parse_real(std::string_view token, double& out);
bool parse_integer(std::string_view token, long long& out);

}  // namespace hexgap::io
