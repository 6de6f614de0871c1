#include "tools/io/text_scanner.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace hexgap::io {

std::string read_file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseFailure(path + ": cannot open the file for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw ParseFailure(path + ": read error");
  return ss.str();
}

std::string extension_of(const std::string& path) {
  auto slash = path.find_last_of('/');
  auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

bool parse_real(std::string_view token, double& out) {
  if (token.empty() || token.size() > 64) return false;
  char buf[65];
  token.copy(buf, token.size());
  buf[token.size()] = '\0';
  char* end = nullptr;
  errno = 0;
  out = std::strtod(buf, &end);
  if (end != buf + token.size()) return false;
  return std::isfinite(out);  // rejects nan, inf and overflow to inf
}

bool parse_integer(std::string_view token, long long& out) {
  if (token.empty() || token.size() > 32) return false;
  char buf[33];
  token.copy(buf, token.size());
  buf[token.size()] = '\0';
  char* end = nullptr;
  errno = 0;
  out = std::strtoll(buf, &end, 10);
  return end == buf + token.size() && errno == 0;
}

TextScanner::TextScanner(std::string path, std::string_view text, char comment)
    : path_(std::move(path)), text_(text), comment_(comment) {}

void TextScanner::fail(const std::string& message) const {
  throw ParseFailure(path_ + ":" + std::to_string(line_) + ": " + message);
}

void TextScanner::seek(std::size_t offset) {
  offset = std::min(offset, text_.size());
  for (; pos_ < offset; ++pos_)
    if (text_[pos_] == '\n') ++line_;
}

void TextScanner::skip_space_and_comments() {
  while (pos_ < text_.size()) {
    char c = text_[pos_];
    if (c == '\n') {
      ++line_;
      ++pos_;
    } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
      ++pos_;
    } else if (comment_ != 0 && c == comment_) {
      while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    } else {
      break;
    }
  }
}

bool TextScanner::at_end() {
  skip_space_and_comments();
  return pos_ >= text_.size();
}

std::string_view TextScanner::peek() {
  skip_space_and_comments();
  std::size_t end = pos_;
  while (end < text_.size() && !std::isspace(static_cast<unsigned char>(text_[end])) &&
         !(comment_ != 0 && text_[end] == comment_))
    ++end;
  return text_.substr(pos_, end - pos_);
}

std::string_view TextScanner::token(const char* what) {
  std::string_view t = peek();
  if (t.empty()) {
    if (pos_ < text_.size() && text_[pos_] == '\0')
      fail(std::string("binary data (NUL byte) where ") + what + " was expected");
    fail(std::string("unexpected end of file: expected ") + what);
  }
  pos_ += t.size();
  return t;
}

namespace {
thread_local bool non_finite_coordinates = false;
}  // namespace

NonFiniteCoordinates::NonFiniteCoordinates(bool allow) : previous_(non_finite_coordinates) {
  non_finite_coordinates = allow;
}
NonFiniteCoordinates::~NonFiniteCoordinates() { non_finite_coordinates = previous_; }
bool non_finite_coordinates_allowed() { return non_finite_coordinates; }

double TextScanner::coordinate(const char* what) {
  if (!non_finite_coordinates) return real(what);
  std::string_view t = token(what);
  double v;
  if (parse_real(t, v)) return v;
  // A complete token that strtod reads as nan or inf.
  std::string buf(t.substr(0, 64));
  char* end = nullptr;
  const double w = std::strtod(buf.c_str(), &end);
  if (t.size() <= 64 && end == buf.c_str() + buf.size() && !std::isfinite(w)) return w;
  fail(std::string("expected ") + what + " (a number), found '" + std::string(t.substr(0, 40)) + "'");
}

double TextScanner::real(const char* what) {
  std::string_view t = token(what);
  double v;
  if (!parse_real(t, v))
    fail(std::string("expected ") + what + " (a finite number), found '" + std::string(t.substr(0, 40)) + "'");
  return v;
}

long long TextScanner::integer(const char* what) {
  std::string_view t = token(what);
  long long v;
  if (!parse_integer(t, v))
    fail(std::string("expected ") + what + " (an integer), found '" + std::string(t.substr(0, 40)) + "'");
  return v;
}

long long TextScanner::integer_in(const char* what, long long min, long long max) {
  long long v = integer(what);
  if (v < min || v > max)
    fail(std::string(what) + " " + std::to_string(v) + " is out of range [" + std::to_string(min) + ", " +
         std::to_string(max) + "]");
  return v;
}

std::vector<std::string_view> TextScanner::rest_of_line() {
  std::vector<std::string_view> out;
  while (pos_ < text_.size() && text_[pos_] != '\n') {
    char c = text_[pos_];
    // Every white space but the line end separates tokens (a form feed once
    // made this loop spin: fuzz finding, see tests/io_malformed_test.cpp).
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++pos_;
      continue;
    }
    if (comment_ != 0 && c == comment_) {
      while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      break;
    }
    std::size_t end = pos_;
    while (end < text_.size() && !std::isspace(static_cast<unsigned char>(text_[end]))) ++end;
    out.push_back(text_.substr(pos_, end - pos_));
    pos_ = end;
  }
  return out;
}

bool TextScanner::next_line(std::vector<std::string_view>& tokens) {
  for (;;) {
    if (pos_ >= text_.size()) return false;
    if (text_[pos_] == '\n') {
      ++pos_;
      ++line_;
    }
    tokens = rest_of_line();
    if (!tokens.empty()) return true;
    if (pos_ >= text_.size()) return false;
  }
}

void TextScanner::expect(std::string_view keyword) {
  std::string_view t = token(std::string(keyword).c_str());
  if (t != keyword) fail("expected '" + std::string(keyword) + "', found '" + std::string(t.substr(0, 40)) + "'");
}

void TextScanner::check_count_fits(long long count, std::size_t min_bytes_each, const char* what) const {
  if (count < 0) fail(std::string("negative number of ") + what);
  if (static_cast<unsigned long long>(count) > remaining_bytes() / min_bytes_each + 1)
    fail("the header declares " + std::to_string(count) + " " + what +
         " but the file is too short to hold them (truncated?)");
}

}  // namespace hexgap::io
