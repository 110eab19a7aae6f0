#include "sim/atomic_file.hpp"
#include "../support/files.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace {

using herdsim_test::slurp;

std::filesystem::path tempDir() {
  auto dir = std::filesystem::temp_directory_path() /
             ("herdsim-atomic-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
              "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(AtomicFile, CommitReplacesOldContents) {
  const auto dir = tempDir();
  const auto path = dir / "out.txt";
  sim::writeFileAtomic(path, "old");
  sim::writeFileAtomic(path, "new contents");
  EXPECT_EQ(slurp(path), "new contents");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1);
}

TEST(AtomicFile, UncommittedLeavesOldFileAndNoTemporary) {
  const auto dir = tempDir();
  const auto path = dir / "out.txt";
  sim::writeFileAtomic(path, "good");
  {
    sim::AtomicFile file(path);
    file.stream() << "half-written";
  }
  EXPECT_EQ(slurp(path), "good");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1);
}

TEST(AtomicFile, UnwritableDirectoryThrowsNamingPath) {
  try {
    sim::AtomicFile file("/nonexistent-dir-herdsim/x.txt");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir-herdsim/x.txt"), std::string::npos);
  }
}

}  // namespace
