// Replays the committed fuzz seed corpus through parser + decoder (fuzz_one.hpp), so the asan preset checks it
// with ASan/UBSan without clang or libFuzzer.
#include "fuzz_one.hpp"

#include <gtest/gtest.h>

#include <dirent.h>

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace {

TEST(FuzzCorpus, EverySeedReplaysClean) {
  const std::string dir = std::string(QORIENT_SOURCE_DIR) + "/tests/platform/fuzz/corpus";
  DIR* dp = ::opendir(dir.c_str());
  ASSERT_NE(dp, nullptr) << dir;
  int files = 0;
  while (const dirent* e = ::readdir(dp)) {
    const std::string name = e->d_name;
    if (name == "." || name == "..") continue;
    std::ifstream in(dir + "/" + name, std::ios::binary);
    const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_TRUE(qorient_test::fuzz_one(bytes.data(), bytes.size())) << name;
    ++files;
  }
  ::closedir(dp);
  EXPECT_GE(files, 20);
}

}  // namespace
