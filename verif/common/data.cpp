// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
#include "data.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

#ifndef OMU_REPO_DATA
#error "OMU_REPO_DATA (the repository's data/ directory) must be defined"
#endif
#ifndef OMU_DATA_DIR_DEFAULT
#error "OMU_DATA_DIR_DEFAULT (the configured OMU_DATA_DIR) must be defined"
#endif

namespace omu::tb {

bool ci() {
  const char* v = std::getenv("CI");
  return v && std::string(v) == "true";
}

std::string data_dir(DataSet set) {
  if (set == DataSet::kRepo) return OMU_REPO_DATA;
  const char* d = std::getenv("OMU_DATA");
  return d && *d ? std::string(d) : std::string(OMU_DATA_DIR_DEFAULT);
}

std::string data_file(DataSet set, const std::string& rel, const char* file, int line) {
  const std::string dir = data_dir(set);
  const std::string path = dir + "/" + rel;
  if (::access(path.c_str(), R_OK) == 0) return path;
  const char* env = std::getenv("OMU_DATA");
  std::string where = set == DataSet::kRepo ? "the repository's data/ (" + dir + ")"
                                            : "the shared data sets (" + dir +
                                                  (env && *env ? ", from OMU_DATA" : ", the configured OMU_DATA_DIR") + ")";
  const bool fail = ci();
  const std::string why = "data set missing: " + rel + " is not in " + where +
                          (fail ? "; CI=true: a missing data set is a failure"
                                : "; skipped (with CI=true this fails; -DOMU_DATA_DIR=... or OMU_DATA=... points elsewhere)");
  GTEST_MESSAGE_AT_(file, line, why.c_str(),
                    fail ? ::testing::TestPartResult::kNonFatalFailure : ::testing::TestPartResult::kSkip);
  return "";
}

}  // namespace omu::tb
