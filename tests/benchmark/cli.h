// Running the `dodgebench` executable as a user does, for the tests of tests/benchmark/.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

namespace dodge::cli_test {

struct Result {
  int exit_code;
  std::string output;  // stdout and stderr
};

// A shell command line, its output and exit code (-1 when it did not exit).
inline Result Shell(const std::string& command) {
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return {-1, "popen failed"};
  std::string output;
  std::array<char, 4096> buffer;
  size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) output.append(buffer.data(), n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

inline Result Dodgebench(const std::string& args) {
  return Shell(std::string(DODGEBENCH_BIN) + " " + args);
}

inline std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

}  // namespace dodge::cli_test
