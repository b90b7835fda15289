#pragma once
// Small allocation-free scanners for the text mesh formats: lines with their numbers, words of a
// line, and a word stream that spans lines. Used by the mesh file parsers.

#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace glint::detail {

inline bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
}

// Splits one line into whitespace-separated words.
class Words {
 public:
  explicit Words(std::string_view line) : rest_(line) {}
  bool next(std::string_view& word) {
    std::size_t i = 0;
    while (i < rest_.size() && is_space(rest_[i]))
      ++i;
    if (i == rest_.size()) return false;
    std::size_t j = i;
    while (j < rest_.size() && !is_space(rest_[j]))
      ++j;
    word = rest_.substr(i, j - i);
    rest_.remove_prefix(j);
    return true;
  }
  std::string_view rest() const { return rest_; }

 private:
  std::string_view rest_;
};

// Iterates the lines of a text; numbers start at 1.
class Lines {
 public:
  explicit Lines(std::string_view text, std::size_t start = 0) : text_(text), pos_(start) {}
  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    std::size_t end = text_.find('\n', pos_);
    if (end == std::string_view::npos) end = text_.size();
    line = text_.substr(pos_, end - pos_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos_ = end + 1;
    ++number_;
    return true;
  }
  std::size_t number() const { return number_; }
  std::size_t offset() const { return pos_ < text_.size() ? pos_ : text_.size(); }
  void set_number(std::size_t n) { number_ = n; }

 private:
  std::string_view text_;
  std::size_t pos_;
  std::size_t number_ = 0;
};

// Words across line breaks, remembering the line of the last word.
class WordStream {
 public:
  WordStream(std::string_view text, std::size_t start, std::size_t first_line)
      : text_(text), pos_(start), line_(first_line) {}
  bool next(std::string_view& word) {
    while (pos_ < text_.size() && is_space(text_[pos_])) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
    if (pos_ >= text_.size()) return false;
    std::size_t j = pos_;
    while (j < text_.size() && !is_space(text_[j]))
      ++j;
    word = text_.substr(pos_, j - pos_);
    pos_ = j;
    return true;
  }
  // Skips to the start of the next line.
  void skip_line() {
    while (pos_ < text_.size() && text_[pos_] != '\n')
      ++pos_;
  }
  std::size_t line() const { return line_; }

 private:
  std::string_view text_;
  std::size_t pos_;
  std::size_t line_;
};

inline bool parse_double(std::string_view s, double& out) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && ptr == s.data() + s.size();
}

inline bool parse_finite(std::string_view s, double& out) {
  return parse_double(s, out) && std::isfinite(out);
}

inline bool parse_int(std::string_view s, std::int64_t& out) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && ptr == s.data() + s.size();
}

inline std::string line_place(std::size_t line) {
  return "line " + std::to_string(line);
}

// "but only N vertices exist (indices first to last)" for index errors; OBJ counts from 1.
inline std::string vertex_range(std::size_t vertices, std::size_t first_index = 0) {
  if (vertices == 0) return "but no vertices precede it";
  return "but only " + std::to_string(vertices) + " vertices exist (indices "
         + std::to_string(first_index) + " to " + std::to_string(vertices - 1 + first_index) + ")";
}

// Quotes a word for an error message, shortened and with control bytes escaped.
std::string quote(std::string_view word);

}  // namespace glint::detail
