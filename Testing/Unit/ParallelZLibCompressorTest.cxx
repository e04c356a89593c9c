// The .vtu writer's compressor: what it deflates, VTK's own zlib compressor (the one a
// reader of the file uses) inflates back byte for byte, whatever the size of the block
// against its pieces, and the bytes do not depend on the thread count.
#include <gtest/gtest.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkZLibDataCompressor.h>
#include <zlib.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "ParallelZLibCompressor.h"
#include "dsc/Parallel.h"

namespace {

using dsc::detail::ParallelZLibCompressor;

// Bytes that compress (runs and repeated words, like a mesh's arrays) with noise in them.
std::vector<unsigned char> block(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<unsigned char> b(n);
  for (std::size_t i = 0; i < n; ++i) b[i] = (i / 64) % 7 == 0 ? static_cast<unsigned char>(rng()) : static_cast<unsigned char>(i / 8);
  return b;
}

std::vector<unsigned char> deflated(const std::vector<unsigned char>& data, int threads, int level = 5) {
  std::vector<unsigned char> out;
  dsc::withThreads(threads, [&] {
    vtkNew<ParallelZLibCompressor> zlib;
    zlib->SetCompressionLevel(level);
    vtkSmartPointer<vtkUnsignedCharArray> c = vtkSmartPointer<vtkUnsignedCharArray>::Take(zlib->Compress(data.data(), data.size()));
    ASSERT_NE(c, nullptr);
    out.assign(c->GetPointer(0), c->GetPointer(0) + c->GetNumberOfValues());
  });
  return out;
}

// zlib's own one-shot inflate, which checks the header and the Adler-32 trailer; Z_OK
// only for a whole, valid stream of exactly `size` bytes.
int inflateStatus(const std::vector<unsigned char>& z, std::size_t size) {
  std::vector<unsigned char> out(size + 1);
  uLongf n = static_cast<uLongf>(out.size());
  const int status = uncompress(out.data(), &n, z.data(), static_cast<uLong>(z.size()));
  return status == Z_OK && n != size ? Z_DATA_ERROR : status;
}

std::vector<unsigned char> inflatedByVtk(const std::vector<unsigned char>& z, std::size_t size) {
  vtkNew<vtkZLibDataCompressor> vtkZlib;
  std::vector<unsigned char> out(size + 1, 0xAB);
  const std::size_t n = vtkZlib->Uncompress(z.data(), z.size(), out.data(), size);
  out.resize(n);
  return out;
}

TEST(ParallelZLibCompressor, VtksZlibInflatesEveryBlockSizeBack) {
  constexpr std::size_t kPiece = std::size_t{1} << 20;
  for (const std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{1000}, kPiece - 1, kPiece, kPiece + 1,
                              3 * kPiece + kPiece / 2, 5 * kPiece}) {
    const std::vector<unsigned char> data = block(n, static_cast<unsigned>(n));
    const std::vector<unsigned char> z = deflated(data, 2);
    EXPECT_EQ(inflateStatus(z, n), Z_OK) << n << " bytes";
    EXPECT_EQ(inflatedByVtk(z, n), data) << n << " bytes";
    if (n > 100000) {
      EXPECT_LT(z.size(), n / 2) << n << " bytes: the pieces must go on from each other's dictionary";
    }
  }
}

TEST(ParallelZLibCompressor, IncompressibleDataFitsTheBoundAndComesBack) {
  std::mt19937 rng(7);
  std::vector<unsigned char> data(3 * (std::size_t{1} << 20) + 12345);
  for (auto& b : data) b = static_cast<unsigned char>(rng());
  vtkNew<ParallelZLibCompressor> zlib;
  zlib->SetCompressionLevel(9);
  const std::vector<unsigned char> z = deflated(data, 4, 9);
  EXPECT_LE(z.size(), zlib->GetMaximumCompressionSpace(data.size()));
  EXPECT_EQ(inflatedByVtk(z, data.size()), data);
}

TEST(ParallelZLibCompressor, TheBytesDoNotDependOnTheThreadCount) {
  const std::vector<unsigned char> data = block(6 * (std::size_t{1} << 20) + 77, 3);
  const std::vector<unsigned char> one = deflated(data, 1);
  EXPECT_EQ(deflated(data, 2), one);
  EXPECT_EQ(deflated(data, 4), one);
}

TEST(ParallelZLibCompressor, FilesNameTheCompressorTheirReadersUse) {
  vtkNew<ParallelZLibCompressor> zlib;
  EXPECT_EQ(std::string(zlib->GetClassName()), "vtkZLibDataCompressor");
}

}  // namespace
