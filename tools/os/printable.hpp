#pragma once
// User strings (names, keys, values, paths) on their way to a terminal or a message.
//
// A scenario file from a stranger may hold bytes that a terminal acts on (ESC sequences that
// move the cursor, retitle the window or hide text) or bytes that are not UTF-8. Every message
// that echoes a user string passes it through printable(), and the loader rejects strings that
// are not UTF-8 (docs/scenario-format.md, "Strings"). Header only, in the os room (the one every
// room may use): every command prints user strings and messages.

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace formsim {

namespace printable_detail {

/// Length of the well-formed UTF-8 sequence at text[k], or 0 when there is none.
inline std::size_t sequenceLength(std::string_view text, std::size_t k, std::uint32_t& code) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  const unsigned char b0 = byte(k);
  if (b0 < 0x80) {
    code = b0;
    return 1;
  }
  std::size_t n;
  std::uint32_t min;
  if (b0 >= 0xC2 && b0 <= 0xDF) {
    n = 2, min = 0x80, code = b0 & 0x1Fu;
  } else if (b0 >= 0xE0 && b0 <= 0xEF) {
    n = 3, min = 0x800, code = b0 & 0x0Fu;
  } else if (b0 >= 0xF0 && b0 <= 0xF4) {
    n = 4, min = 0x10000, code = b0 & 0x07u;
  } else {
    return 0;  // a continuation byte, C0/C1 (overlong two-byte lead) or F5..FF
  }
  if (k + n > text.size()) return 0;
  for (std::size_t i = 1; i < n; ++i) {
    const unsigned char b = byte(k + i);
    if ((b & 0xC0u) != 0x80u) return 0;
    code = (code << 6) | (b & 0x3Fu);
  }
  if (code < min || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return 0;
  return n;
}

}  // namespace printable_detail

/// True when `text` is well-formed UTF-8 (RFC 3629: no overlong forms, no surrogates, nothing
/// above U+10FFFF).
inline bool isValidUtf8(std::string_view text) {
  for (std::size_t k = 0; k < text.size();) {
    std::uint32_t code = 0;
    const std::size_t n = printable_detail::sequenceLength(text, k, code);
    if (n == 0) return false;
    k += n;
  }
  return true;
}

/// `text` with every byte a terminal could act on written as an escape: C0 controls and DEL
/// as \n, \t, \r or \xNN, C1 controls (U+0080..U+009F) and the bidirectional overrides
/// (U+202A..U+202E, U+2066..U+2069) as \u0080.., bytes that are not part of well-formed UTF-8
/// as \xNN. Printable ASCII and other UTF-8 characters are kept as they are. With
/// `keep_lines`, line feeds and tabs are kept (see terminalSafe).
inline std::string printable(std::string_view text, bool keep_lines = false) {
  std::string out;
  out.reserve(text.size());
  char buf[16];
  for (std::size_t k = 0; k < text.size();) {
    std::uint32_t code = 0;
    const std::size_t n = printable_detail::sequenceLength(text, k, code);
    if (n == 0) {
      std::snprintf(buf, sizeof buf, "\\x%02X", static_cast<unsigned char>(text[k]));
      out += buf;
      ++k;
      continue;
    }
    if (keep_lines && (code == '\n' || code == '\t')) {
      out += static_cast<char>(code);
    } else if (code == '\n') {
      out += "\\n";
    } else if (code == '\t') {
      out += "\\t";
    } else if (code == '\r') {
      out += "\\r";
    } else if (code < 0x20 || code == 0x7F) {
      std::snprintf(buf, sizeof buf, "\\x%02X", static_cast<unsigned>(code));
      out += buf;
    } else if ((code >= 0x80 && code <= 0x9F) || (code >= 0x202A && code <= 0x202E) ||
               (code >= 0x2066 && code <= 0x2069)) {
      // C1 controls (0x9B is a one-byte CSI on some terminals) and the bidirectional
      // overrides, which reorder the text that is shown.
      std::snprintf(buf, sizeof buf, "\\u%04X", static_cast<unsigned>(code));
      out += buf;
    } else {
      out.append(text.substr(k, n));
    }
    k += n;
  }
  return out;
}

/// A whole message on its way to the terminal (the last step before stderr, in every
/// command): formsim's own line breaks and tabs are kept, every other byte a terminal could
/// act on is escaped as printable() does. User strings inside a message have already passed
/// through printable(), so a line break left here is formsim's; this is the net for the bytes
/// of a stranger's file that reach a message by another way (a CSV cell in a reader's error,
/// a library's message quoting its input).
inline std::string terminalSafe(std::string_view message) { return printable(message, /*keep_lines=*/true); }

}  // namespace formsim
