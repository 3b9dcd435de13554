// TextReader — the tokenizer under every text-format reader.
//
// Knows about '#' comments (to end of line), blank lines, CRLF and lines of any length. A
// "record" is one line with at least one token. Errors carry "name:line: ..." and are thrown as
// Error{Input}. Numbers are parsed strictly: the whole token must be the number, doubles must be
// finite, integers must fit in an int.
#pragma once

#include <string>
#include <string_view>

namespace tetmesh::io {

class TextReader {
 public:
  TextReader(std::string_view text, std::string name);

  // Moves to the next line that holds a token; false at the end of the text.
  bool next_record();
  // True when the current record has no tokens left.
  bool at_record_end();
  // True when the whole text has no tokens left (from the current position).
  bool at_end();

  // Next token of the current record; fails with "expected <what>" when the record is used up.
  std::string_view take(const char* what);
  // Next token, continuing onto later lines when the current record is used up.
  std::string_view take_continued(const char* what);

  int take_int(const char* what) { return to_int(take(what), what); }
  double take_double(const char* what) { return to_double(take(what), what); }
  int take_int_continued(const char* what) { return to_int(take_continued(what), what); }
  double take_double_continued(const char* what) {
    return to_double(take_continued(what), what);
  }

  int to_int(std::string_view token, const char* what) const;
  double to_double(std::string_view token, const char* what) const;

  // Line number (1-based) of the current record.
  int line() const { return line_; }
  const std::string& name() const { return name_; }
  // Bytes not consumed yet (for readers that size allocations from the file, not the header).
  std::size_t remaining_bytes() const { return text_.size() - pos_; }
  // The unread text, for a reader that scans it by other means (see point_lines_scan.h), and
  // the move past all of it once that succeeded.
  std::string_view rest() const { return text_.substr(pos_); }
  void skip_rest() {
    pos_ = text_.size();
    in_record_ = false;
  }

  [[noreturn]] void fail(const std::string& message) const;

 private:
  void skip_blanks_in_line();

  std::string_view text_;
  std::string name_;
  std::size_t pos_ = 0;   // next unread byte
  int line_ = 0;          // line of the current record
  int next_line_ = 1;     // line number at pos_
  bool in_record_ = false;
};

}  // namespace tetmesh::io
