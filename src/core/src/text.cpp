#include "grab_tamp/core/text.h"

#include <algorithm>
#include <cctype>

namespace grab_tamp::core {

std::string joined(const std::vector<std::string>& items, const std::string& separator) {
  std::string text;
  for (const auto& item : items) text += (text.empty() ? "" : separator) + item;
  return text;
}

std::string replaceAll(std::string text, const std::string& from, const std::string& to) {
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) text.replace(at, from.size(), to);
  return text;
}

bool endsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string lowerCase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
  return text;
}

namespace {

// The bytes a sequence led by `lead` takes, and the range its second byte
// must lie in (which rules out overlong forms, surrogates and code points
// past U+10FFFF); 0 for a byte that cannot lead.
struct Utf8Lead {
  int length;
  unsigned char low, high;
};

Utf8Lead utf8Lead(unsigned char lead) {
  if (lead < 0x80) return {1, 0, 0};
  if (lead >= 0xC2 && lead <= 0xDF) return {2, 0x80, 0xBF};
  if (lead == 0xE0) return {3, 0xA0, 0xBF};
  if (lead == 0xED) return {3, 0x80, 0x9F};
  if (lead >= 0xE1 && lead <= 0xEF) return {3, 0x80, 0xBF};
  if (lead == 0xF0) return {4, 0x90, 0xBF};
  if (lead >= 0xF1 && lead <= 0xF3) return {4, 0x80, 0xBF};
  if (lead == 0xF4) return {4, 0x80, 0x8F};
  return {0, 0, 0};
}

}  // namespace

std::optional<size_t> malformedUtf8At(const std::string& text) {
  const auto byte = [&](size_t i) { return static_cast<unsigned char>(text[i]); };
  for (size_t i = 0; i < text.size();) {
    const Utf8Lead lead = utf8Lead(byte(i));
    if (lead.length == 0) return i;
    if (lead.length > 1) {
      if (i + 1 >= text.size() || byte(i + 1) < lead.low || byte(i + 1) > lead.high) return i + 1;
      for (int k = 2; k < lead.length; ++k)
        if (i + k >= text.size() || (byte(i + k) & 0xC0) != 0x80) return i + k;
    }
    i += static_cast<size_t>(lead.length);
  }
  return std::nullopt;
}

}  // namespace grab_tamp::core
