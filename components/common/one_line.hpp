// One-line error messages: the errors of every file and message reader quote what
// the user wrote (a key, a value, the YAML parser's own text), which may hold a
// line break or another control character; one_line() writes those as escapes so
// that each error stays the one line the user (and a log reader) expects.
#ifndef PASILLO_COMPONENTS_COMMON_ONE_LINE_HPP
#define PASILLO_COMPONENTS_COMMON_ONE_LINE_HPP

#include <string>

namespace pasillo {

/// text with \n, \r, \t as those escapes and any other control byte as \xNN.
inline std::string one_line(const std::string& text) {
  static const char kHex[] = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (u < 0x20u || u == 0x7fu) {
      out += "\\x";
      out += kHex[u >> 4];
      out += kHex[u & 0x0fu];
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace pasillo

#endif  // PASILLO_COMPONENTS_COMMON_ONE_LINE_HPP
