#include "ParallelZLibCompressor.h"

#include <vtkObjectFactory.h>
#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <vector>

#include "dsc/Parallel.h"

namespace dsc::detail {

vtkStandardNewMacro(ParallelZLibCompressor);

namespace {

constexpr size_t kPiece = size_t{1} << 20;     // bytes deflated by one task
constexpr size_t kDictionary = size_t{1} << 15;  // deflate's window: the tail a piece continues from
constexpr size_t kHeader = 2, kTrailer = 4;
constexpr size_t kFlushMarker = 5;  // an empty stored block after each sync flush
constexpr size_t kGrowth = 64;       // per piece, beyond zlib's bound

size_t pieceCount(size_t size) { return std::max<size_t>(1, (size + kPiece - 1) / kPiece); }

// The bound zlib promises for n bytes through the open raw deflate stream z, plus the
// flush marker and the growth allowance.
size_t streamBound(z_stream& z, size_t n) { return deflateBound(&z, static_cast<uLong>(n)) + kFlushMarker + kGrowth; }

// The same for a raw deflate of n bytes at `level`, from a stream opened only to ask.
size_t pieceBound(size_t n, int level) {
  z_stream z{};
  if (deflateInit2(&z, level, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY) != Z_OK) return 0;
  const size_t bound = streamBound(z, n);
  deflateEnd(&z);
  return bound;
}

}  // namespace

size_t ParallelZLibCompressor::GetMaximumCompressionSpace(size_t size) {
  const size_t pieces = pieceCount(size);
  return kHeader + kTrailer + (pieces - 1) * pieceBound(kPiece, CompressionLevel) +
         pieceBound(size - (pieces - 1) * kPiece, CompressionLevel);
}

size_t ParallelZLibCompressor::CompressBuffer(unsigned char const* data, size_t size, unsigned char* out,
                                              size_t space) {
  const size_t pieces = pieceCount(size);
  const int level = CompressionLevel;
  std::vector<std::vector<unsigned char>> deflated(pieces);
  std::vector<uLong> checksum(pieces, 0);
  std::vector<int> failed(pieces, 0);
  parallelFor(pieces, 1, [&](size_t begin, size_t end) {
    for (size_t k = begin; k < end; ++k) {
      const size_t lo = k * kPiece, n = std::min(kPiece, size - lo);
      const bool last = k + 1 == pieces;
      z_stream z{};
      if (deflateInit2(&z, level, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY) != Z_OK) {
        failed[k] = 1;
        continue;
      }
      std::vector<unsigned char>& buffer = deflated[k];
      buffer.resize(streamBound(z, n));
      if (k > 0) {
        const size_t d = std::min(kDictionary, lo);
        deflateSetDictionary(&z, data + lo - d, static_cast<uInt>(d));
      }
      z.next_in = const_cast<Bytef*>(data + lo);
      z.avail_in = static_cast<uInt>(n);
      // A sync flush ends the piece on a byte boundary without ending the stream; the
      // last piece finishes it. The bound holds for a finish; a flush may need a little
      // more, so the buffer grows until deflate has said everything.
      size_t written = 0;
      for (;;) {
        z.next_out = buffer.data() + written;
        z.avail_out = static_cast<uInt>(buffer.size() - written);
        const int status = deflate(&z, last ? Z_FINISH : Z_SYNC_FLUSH);
        written = buffer.size() - z.avail_out;
        const bool done = last ? status == Z_STREAM_END : (status == Z_OK && z.avail_in == 0 && z.avail_out > 0);
        if (done) break;
        if ((status != Z_OK && status != Z_BUF_ERROR) || z.avail_out > 0) {
          failed[k] = 1;
          break;
        }
        buffer.resize(buffer.size() + kGrowth);
      }
      buffer.resize(written);
      deflateEnd(&z);
      checksum[k] = adler32(adler32(0L, Z_NULL, 0), data + lo, static_cast<uInt>(n));
    }
  });
  size_t total = kHeader + kTrailer;
  for (size_t k = 0; k < pieces; ++k) {
    if (failed[k]) {
      vtkErrorMacro("zlib could not deflate a block of " << size << " bytes");
      return 0;
    }
    total += deflated[k].size();
  }
  if (total > space) {
    vtkErrorMacro("the deflated block does not fit its buffer");
    return 0;
  }
  // The zlib header (deflate, 32 KB window, no preset dictionary), the pieces, and the
  // Adler-32 of the whole block, big-endian.
  unsigned char* p = out;
  *p++ = 0x78;
  *p++ = 0x9c;
  uLong adler = checksum[0];
  for (size_t k = 0; k < pieces; ++k) {
    std::memcpy(p, deflated[k].data(), deflated[k].size());
    p += deflated[k].size();
    if (k > 0) adler = adler32_combine(adler, checksum[k], static_cast<z_off_t>(std::min(kPiece, size - k * kPiece)));
  }
  for (int shift = 24; shift >= 0; shift -= 8) *p++ = static_cast<unsigned char>((adler >> shift) & 0xff);
  return static_cast<size_t>(p - out);
}

}  // namespace dsc::detail
