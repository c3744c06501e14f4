#include "shadergrade/text.hpp"

#include <xxhash.h>

#include <algorithm>
#include <cctype>
#include <cstdio>

namespace sg {

namespace {
std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}
}  // namespace

int name_distance(std::string_view a, std::string_view b) {
  // Edit distance in half-steps: a case-only difference costs 1, any other edit 2.
  std::vector<int> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = static_cast<int>(2 * j);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = static_cast<int>(2 * i);
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const char ca = a[i - 1], cb = b[j - 1];
      int sub = 2;
      if (ca == cb) {
        sub = 0;
      } else if (std::tolower(static_cast<unsigned char>(ca)) ==
                 std::tolower(static_cast<unsigned char>(cb))) {
        sub = 1;
      }
      cur[j] = std::min({prev[j] + 2, cur[j - 1] + 2, prev[j - 1] + sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string closest_name(std::string_view name, const std::vector<std::string>& candidates) {
  // One name contains the other ("uLight" in "uLightPos"), ignoring case.
  const std::string ln = lower(name);
  auto contains = [&ln](const std::string& candidate) {
    const std::string lc = lower(candidate);
    return ln.size() >= 3 && lc.size() >= 3 &&
           (lc.find(ln) != std::string::npos || ln.find(lc) != std::string::npos);
  };
  std::string best;
  int best_score = 0;
  int best_distance = 0;
  for (const std::string& c : candidates) {
    const int d = name_distance(name, c);
    const int score = 2 * d - (contains(c) ? 1 : 0);  // containment breaks ties
    if (best.empty() || score < best_score) best = c, best_score = score, best_distance = d;
  }
  if (best.empty()) return best;
  // Close enough: at most a third of the longer name changed (at least 2 edits
  // allowed), or one name contains the other.
  const std::size_t longer = std::max(name.size(), best.size());
  const int limit = 2 * static_cast<int>(std::max<std::size_t>(2, longer / 3));
  if (best_distance <= limit || contains(best)) return best;
  return "";
}

std::string join_names(const std::vector<std::string>& names, std::string_view last) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += (i + 1 == names.size()) ? std::string(last) : std::string(", ");
    out += names[i];
  }
  return out;
}

std::uint64_t content_hash(const void* data, std::size_t size, std::uint64_t seed) {
  return XXH64(data, size, seed);
}

std::string hex64(std::uint64_t value) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(value));
  return buf;
}

std::string valid_utf8(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  std::size_t i = 0;
  while (i < text.size()) {
    const unsigned char c = byte(i);
    // The length of the sequence c starts, and the range its second byte
    // must lie in (which rules out overlong forms, surrogates and > U+10FFFF).
    std::size_t length = 0;
    unsigned char low = 0x80, high = 0xBF;
    if (c < 0x80) {
      length = 1;
    } else if (c >= 0xC2 && c <= 0xDF) {
      length = 2;
    } else if (c >= 0xE0 && c <= 0xEF) {
      length = 3;
      if (c == 0xE0) low = 0xA0;
      if (c == 0xED) high = 0x9F;
    } else if (c >= 0xF0 && c <= 0xF4) {
      length = 4;
      if (c == 0xF0) low = 0x90;
      if (c == 0xF4) high = 0x8F;
    }
    bool ok = length > 0 && i + length <= text.size();
    for (std::size_t k = 1; ok && k < length; ++k) {
      const unsigned char b = byte(i + k);
      ok = k == 1 ? (b >= low && b <= high) : (b >= 0x80 && b <= 0xBF);
    }
    if (ok) {
      out.append(text.substr(i, length));
      i += length;
    } else {
      out += "\xEF\xBF\xBD";  // U+FFFD, for one byte; the next byte starts afresh
      ++i;
    }
  }
  return out;
}

std::string markup_escape(std::string_view text) {
  const std::string valid = valid_utf8(text);
  std::string out;
  out.reserve(valid.size());
  for (char c : valid) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n') break;
        out += c;
    }
  }
  return out;
}

std::string base64(std::string_view bytes) {
  static const char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const std::uint32_t v = static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i])) << 16 |
                            static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i + 1]))
                                << 8 |
                            static_cast<unsigned char>(bytes[i + 2]);
    out += kAlphabet[v >> 18];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  if (i < bytes.size()) {
    std::uint32_t v = static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i])) << 16;
    if (i + 1 < bytes.size())
      v |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i + 1])) << 8;
    out += kAlphabet[v >> 18];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

const std::string& in_language(const std::string& english, const Translations& translations,
                               std::string_view code) {
  if (code == "en") return english;
  const auto it = translations.find(std::string(code));
  return it == translations.end() || it->second.empty() ? english : it->second;
}

std::string& text_to_write(std::string& english, Translations& translations,
                           std::string_view code) {
  return code == "en" ? english : translations[std::string(code)];
}

}  // namespace sg
