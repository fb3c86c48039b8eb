#pragma once
// Internal helpers of the readers: line splitting and number parsing on string_views, so that
// malformed input is reported with its line number and never read past its end.

#include <charconv>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace c3to::io::detail {

/// Walks `text` line by line ('\n' or "\r\n"), counting lines from 1.
class LineReader {
 public:
  explicit LineReader(std::string_view text) : text_(text) {}
  /// The next line without its end-of-line characters; false at the end of the text.
  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    const std::size_t end = text_.find('\n', pos_);
    const std::size_t stop = end == std::string_view::npos ? text_.size() : end;
    line = text_.substr(pos_, stop - pos_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos_ = end == std::string_view::npos ? text_.size() : end + 1;
    ++number_;
    return true;
  }
  std::size_t line_number() const { return number_; }
  /// Offset of the first byte after the last line returned.
  std::size_t offset() const { return pos_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t number_ = 0;
};

inline bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

inline std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

/// Splits on runs of spaces and tabs, and also on single commas when `commas`.
inline void split(std::string_view line, bool commas, std::vector<std::string_view>& tokens) {
  tokens.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (is_space(line[i]) || (commas && line[i] == ','))) {
      // Two commas in a row mean an empty field, which is an error for the caller to see.
      if (commas && line[i] == ',' && i + 1 < line.size() && line[i + 1] == ',') tokens.emplace_back();
      ++i;
    }
    if (i >= line.size()) break;
    const std::size_t start = i;
    while (i < line.size() && !is_space(line[i]) && !(commas && line[i] == ',')) ++i;
    tokens.push_back(line.substr(start, i - start));
  }
}

/// Parses the whole token as a real number (decimal or exponent form, "nan", "inf", optional
/// leading '+'); false for anything else.
inline bool parse_double(std::string_view token, double& value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty()) return false;
  const char* end = token.data() + token.size();
  const auto result = std::from_chars(token.data(), end, value);
  return result.ec == std::errc() && result.ptr == end;
}

inline bool parse_uint64(std::string_view token, std::uint64_t& value) {
  if (token.empty()) return false;
  const char* end = token.data() + token.size();
  const auto result = std::from_chars(token.data(), end, value);
  return result.ec == std::errc() && result.ptr == end;
}

/// Quotes a token for a message, cutting it short when long (fuzzed input has huge tokens).
inline std::string quoted(std::string_view token) {
  // Bytes of a junk file must not reach the terminal raw (escape sequences, binary): anything
  // but printable ASCII is written as \xNN.
  constexpr std::size_t kMax = 40;
  static const char* const kHex = "0123456789abcdef";
  std::string s = "'";
  for (const char c : token.substr(0, kMax)) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte < 0x7f) {
      s += c;
    } else {
      s += "\\x";
      s += kHex[byte >> 4];
      s += kHex[byte & 0xf];
    }
  }
  if (token.size() > kMax) s += "...";
  return s + "'";
}

/// True when `s` ends with `suffix`, ignoring ASCII case.
inline bool ends_with_nocase(std::string_view s, std::string_view suffix) {
  if (s.size() < suffix.size()) return false;
  for (std::size_t i = 0; i < suffix.size(); ++i) {
    const char a = s[s.size() - suffix.size() + i], b = suffix[i];
    if ((a | 0x20) != (b | 0x20)) return false;
  }
  return true;
}

inline std::string at_line(const std::string& origin, std::size_t line) {
  return origin + ":" + std::to_string(line);
}

}  // namespace c3to::io::detail
