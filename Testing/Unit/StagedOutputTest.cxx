// Atomic outputs: a staged file appears only when committed, a transaction's files only
// together, and nothing stays behind when either is abandoned.
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>

#include "TestSupport.h"
#include "dsc/Error.h"
#include "dsc/OutputTransaction.h"
#include "dsc/StagedFile.h"

namespace {

namespace fs = std::filesystem;

std::string text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void write(const std::string& path, const std::string& content) {
  dsc::writeFileAtomically(path, [&](std::ostream& out) { out << content; });
}

}  // namespace

TEST(StagedOutput, ATransactionsFilesAppearOnlyAtCommit) {
  dsc::test::TempDir dir;
  const std::string a = dir.file("a.txt"), b = dir.file("b.txt");
  write(a, "old a");
  {
    dsc::OutputTransaction t;
    write(a, "new a");
    write(b, "new b");
    EXPECT_EQ(text(a), "old a");
    EXPECT_FALSE(fs::exists(b));
    EXPECT_EQ(t.stagedCount(), 2u);
    t.commit();
  }
  EXPECT_EQ(text(a), "new a");
  EXPECT_EQ(text(b), "new b");
  EXPECT_EQ(dsc::test::fileCount(dir.path()), 2u);
}

TEST(StagedOutput, AnAbandonedTransactionLeavesTheOldFilesAndNoTemporaries) {
  dsc::test::TempDir dir;
  const std::string a = dir.file("a.txt"), b = dir.file("b.txt");
  write(a, "old a");
  try {
    dsc::OutputTransaction t;
    write(a, "new a");
    write(b, "new b");
    throw dsc::OutputError("the third output failed");
  } catch (const dsc::OutputError&) {
  }
  EXPECT_EQ(text(a), "old a");
  EXPECT_FALSE(fs::exists(b));
  EXPECT_EQ(dsc::test::fileCount(dir.path()), 1u);
  // No transaction open any more: a write goes straight into place.
  EXPECT_EQ(dsc::OutputTransaction::current(), nullptr);
  write(b, "b");
  EXPECT_EQ(text(b), "b");
}

TEST(StagedOutput, OneTransactionPerThread) {
  dsc::OutputTransaction t;
  EXPECT_THROW(dsc::OutputTransaction{}, dsc::InternalError);
}

TEST(StagedOutput, AReplacedFileKeepsItsModeAndAReadOnlyOneIsRefused) {
  dsc::test::TempDir dir;
  const std::string a = dir.file("a.txt");
  write(a, "old");
  ASSERT_EQ(::chmod(a.c_str(), 0604), 0);
  write(a, "new");
  struct stat st {};
  ASSERT_EQ(::stat(a.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0604u);
  ASSERT_EQ(::chmod(a.c_str(), 0444), 0);
  EXPECT_THROW(write(a, "newer"), dsc::OutputError);
  EXPECT_EQ(text(a), "new");
  EXPECT_EQ(dsc::test::fileCount(dir.path()), 1u);
}

// A killed writer's temporary file (its pid gone), also one that keeps an extension, is
// removed by the next writer of the same name; a live writer's is left alone.
TEST(StagedOutput, LeftoversOfDeadWritersAreRemoved) {
  dsc::test::TempDir dir;
  const std::string dead = dir.file(".l.nii.gz.dscseg-tmp-4194303-3.nii.gz");  // above any pid in use
  const std::string live = dir.file(".l.nii.gz.dscseg-tmp-" + std::to_string(::getpid()) + "-9.nii.gz");
  std::ofstream(dead) << "partial";
  std::ofstream(live) << "in progress";
  dsc::StagedFile f(dir.file("l.nii.gz"), ".nii.gz");
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(live));
  EXPECT_NE(f.writePath().find(".nii.gz.dscseg-tmp-"), std::string::npos);
  EXPECT_EQ(f.writePath().substr(f.writePath().size() - 7), ".nii.gz");
}
