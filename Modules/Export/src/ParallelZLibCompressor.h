// The zlib compressor of the .vtu writer, deflating each block in pieces on all threads.
// VTK's own compressor deflates a block at a time on one thread: at 512^3 that was most
// of the time spent writing the mesh. The pieces are joined into one zlib stream per
// block, as a single deflate would make (pigz's method: each piece ends on a byte
// boundary with a sync flush and starts from the previous piece's last 32 KB as its
// dictionary; the checksum is combined), so every zlib reader, VTK's and meshio's
// included, reads it. The pieces depend on the block only, so the bytes are the same for
// any thread count.
#pragma once

#include <vtkZLibDataCompressor.h>

namespace dsc::detail {

class ParallelZLibCompressor : public vtkZLibDataCompressor {
 public:
  static ParallelZLibCompressor* New();

  // The bound for `size` bytes in pieces: each piece's deflate bound and flush marker.
  size_t GetMaximumCompressionSpace(size_t size) override;

 protected:
  ParallelZLibCompressor() = default;
  ~ParallelZLibCompressor() override = default;
  // The file names the compressor its readers use (the class name): zlib, which this
  // one writes.
  const char* GetClassNameInternal() const override { return "vtkZLibDataCompressor"; }
  vtkObjectBase* NewInstanceInternal() const override { return ParallelZLibCompressor::New(); }
  size_t CompressBuffer(unsigned char const* uncompressedData, size_t uncompressedSize, unsigned char* compressedData,
                        size_t compressionSpace) override;

 private:
  ParallelZLibCompressor(const ParallelZLibCompressor&) = delete;
  void operator=(const ParallelZLibCompressor&) = delete;
};

}  // namespace dsc::detail
