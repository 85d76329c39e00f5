#pragma once
// Small string helpers for messages and templates.
#include <string>
#include <vector>

namespace grab_tamp::core {

// "a, b, c" (or with another separator).
std::string joined(const std::vector<std::string>& items, const std::string& separator = ", ");
// Every occurrence of `from` replaced by `to`, left to right, never rescanning what was inserted.
std::string replaceAll(std::string text, const std::string& from, const std::string& to);

}  // namespace grab_tamp::core
