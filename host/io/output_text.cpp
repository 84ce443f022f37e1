#include "io/output_text.hpp"

namespace rtplan::host {
namespace {

constexpr const char* kReplacement = "\xEF\xBF\xBD";  // U+FFFD

bool continuation(unsigned char c) { return (c & 0xC0u) == 0x80u; }

/// Length of the valid sequence that starts at text[i], or 0 (RFC 3629, table 3-7 of
/// the Unicode standard: the second byte's range depends on the first).
std::size_t sequence_length(std::string_view text, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(text[i + k]); };
  const unsigned char c = b(0);
  if (c < 0x80u) return 1;
  std::size_t n = 0;
  unsigned char lo = 0x80u, hi = 0xBFu;
  if (c >= 0xC2u && c <= 0xDFu) n = 2;
  else if (c >= 0xE0u && c <= 0xEFu) {
    n = 3;
    if (c == 0xE0u) lo = 0xA0u;   // no overlong three-byte forms
    if (c == 0xEDu) hi = 0x9Fu;   // no surrogates
  } else if (c >= 0xF0u && c <= 0xF4u) {
    n = 4;
    if (c == 0xF0u) lo = 0x90u;   // no overlong four-byte forms
    if (c == 0xF4u) hi = 0x8Fu;   // nothing above U+10FFFF
  } else {
    return 0;
  }
  if (i + n > text.size() || b(1) < lo || b(1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k)
    if (!continuation(b(k))) return 0;
  return n;
}

}  // namespace

std::string valid_utf8(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = sequence_length(text, i);
    if (n == 0) {
      out += kReplacement;
      ++i;
    } else {
      out.append(text.substr(i, n));
      i += n;
    }
  }
  return out;
}

std::string csv_quoted(std::string_view text) {
  std::string o = "\"";
  for (const char c : valid_utf8(text)) o += c == '"' ? std::string("\"\"") : std::string(1, c);
  return o + "\"";
}

std::string xml_escape(std::string_view text) {
  std::string out;
  for (const char c : valid_utf8(text)) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string script_safe_json(std::string json) {
  // Built by appending (GCC 12 warns -Wrestrict, falsely, on string::insert of a literal).
  std::string out;
  out.reserve(json.size());
  std::size_t from = 0;
  for (std::size_t p = json.find("</"); p != std::string::npos; p = json.find("</", p + 2)) {
    out.append(json, from, p + 1 - from);
    out += '\\';
    from = p + 1;
  }
  out.append(json, from, std::string::npos);
  return out;
}

}  // namespace rtplan::host
