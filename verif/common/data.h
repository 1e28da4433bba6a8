// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// The one rule for tests that read a data set, in every testbench and host test:
//   - the file is there: the test runs;
//   - it is missing: the test is skipped, and the skip says which file and where it was looked
//     for (GoogleTest prints the reason; ctest lists the test as skipped);
//   - it is missing and the environment has CI=true: the test fails with the same message, so
//     a CI machine without the data cannot pass by skipping.
//
// Two places (DataSet): the repository's data/ (OMU_REPO_DATA, the embedded scan.dat) and the
// shared real data sets ($OMU_DATA, which ctest sets to the CMake cache entry OMU_DATA_DIR;
// without it, OMU_DATA_DIR as configured, ../shared/data by default).
//
//   TEST(X, Y) {
//     OMU_REQUIRE_DATA(path, omu::tb::DataSet::kShared, "octomap/spherical_scan.graph");
//     ... use path ...
//   }
//
// OMU_REQUIRE_DATA returns from the enclosing function when the file is missing: use it in the
// test body (or a function the test body returns from right after).
#pragma once

#include <string>

namespace omu::tb {

enum class DataSet { kRepo, kShared };

// The directory of a data set (no check that it exists).
std::string data_dir(DataSet set);

// The path of `rel` in `set` if it is a readable file; else "" after recording the skip (or,
// with CI=true, the failure) at file:line. One helper for every data-reading test.
std::string data_file(DataSet set, const std::string& rel, const char* file, int line);

// True when the environment variable CI is "true" (GitHub Actions, GitLab CI and others set it).
bool ci();

}  // namespace omu::tb

#define OMU_REQUIRE_DATA(var, set, rel)                                   \
  const std::string var = ::omu::tb::data_file((set), (rel), __FILE__, __LINE__); \
  if (var.empty()) return
