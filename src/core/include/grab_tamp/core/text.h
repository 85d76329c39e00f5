#pragma once
// Small string helpers for messages and templates.
#include <optional>
#include <string>
#include <vector>

namespace grab_tamp::core {

// "a, b, c" (or with another separator).
std::string joined(const std::vector<std::string>& items, const std::string& separator = ", ");
// Every occurrence of `from` replaced by `to`, left to right, never rescanning what was inserted.
std::string replaceAll(std::string text, const std::string& from, const std::string& to);
bool endsWith(const std::string& text, const std::string& suffix);
// ASCII letters lowered, as PDDL compares names.
std::string lowerCase(std::string text);

// The offset of the first byte that is not part of well-formed UTF-8, if any.
std::optional<size_t> malformedUtf8At(const std::string& text);

}  // namespace grab_tamp::core
