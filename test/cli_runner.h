#pragma once
// Runs one of the package's command-line tools and captures what it printed.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <string>

namespace grab_tamp::test {

struct CliRun {
  int exit_code = -1;
  std::string out, err;
  std::string all() const { return out + err; }
};

inline std::string readText(const std::string& path) {
  std::ifstream stream(path);
  return std::string(std::istreambuf_iterator<char>(stream), {});
}

inline CliRun runCli(const std::string& executable, const std::string& arguments) {
  const std::string out = ::testing::TempDir() + "cli_stdout.txt", err = ::testing::TempDir() + "cli_stderr.txt";
  const std::string command = executable + " " + arguments + " > " + out + " 2> " + err;
  const int status = std::system(command.c_str());
  return {WEXITSTATUS(status), readText(out), readText(err)};
}

}  // namespace grab_tamp::test
