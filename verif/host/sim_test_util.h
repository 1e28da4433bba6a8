// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// Helpers of the omu-sim / reader tests: temporary directories, files, running a command.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <iterator>
#include <stdexcept>
#include <string>

namespace omu::test {

class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = info ? std::string(info->test_suite_name()) + "_" + info->name() : "omu";
    for (char& c : name)
      if (c == '/' || c == ' ') c = '_';
    dir_ = std::filesystem::temp_directory_path() / ("omu_sim_test_" + std::to_string(::getpid()) + "_" + name);
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  ~TempDir() {
    if (!std::getenv("OMU_KEEP_TMP")) std::filesystem::remove_all(dir_);
  }
  std::string path(const std::string& rel) const { return (dir_ / rel).string(); }
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
};

inline void write_file(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f << text;
  ASSERT_TRUE(f.good()) << path;
}

inline std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

// The first `fraction` of src's bytes into dst.
inline void truncate_copy(const std::string& src, const std::string& dst, double fraction) {
  const std::string s = read_file(src);
  ASSERT_GT(s.size(), 10u) << src;
  write_file(dst, s.substr(0, static_cast<size_t>(double(s.size()) * fraction)));
}

// fn must throw std::runtime_error whose message contains every one of `parts`.
inline void expect_error(const std::function<void()>& fn, std::initializer_list<std::string> parts) {
  try {
    fn();
    ADD_FAILURE() << "no exception; expected one mentioning \"" << *parts.begin() << "\"";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    for (const std::string& p : parts) EXPECT_NE(m.find(p), std::string::npos) << "\"" << p << "\" not in: " << m;
  }
}

struct RunResult {
  int status = -1;   // exit status, or 128 + signal
  std::string out;   // stdout
  std::string err;   // stderr
};

// Runs a shell command; stdout and stderr captured separately.
inline RunResult run(const std::string& cmd, const std::string& tmp_prefix) {
  RunResult r;
  const std::string out = tmp_prefix + ".stdout", err = tmp_prefix + ".stderr";
  const int st = std::system((cmd + " >'" + out + "' 2>'" + err + "'").c_str());
  if (st == -1) return r;
  if (WIFEXITED(st))
    r.status = WEXITSTATUS(st);
  else if (WIFSIGNALED(st))
    r.status = 128 + WTERMSIG(st);
  r.out = read_file(out);
  r.err = read_file(err);
  return r;
}

}  // namespace omu::test
