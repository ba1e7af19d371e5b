#include "render/fast_png.hpp"

#include <libdeflate.h>

#include <cstring>
#include <memory>
#include <stdexcept>

namespace formsim::render::fastpng {
namespace {

// Level 1 of libdeflate's 0..12: on rendered frames level 2-4 buy 2-6 % smaller files for
// 15-50 % more time (docs/performance.md).
constexpr int kLevel = 1;

struct CompressorFree {
  void operator()(libdeflate_compressor* c) const { libdeflate_free_compressor(c); }
};

// One compressor per thread (FrameSink encodes on several): libdeflate compressors are
// not thread-safe, and allocating one per frame would cost ~1 MB of zeroed tables.
libdeflate_compressor& compressor() {
  thread_local std::unique_ptr<libdeflate_compressor, CompressorFree> c(libdeflate_alloc_compressor(kLevel));
  if (!c) throw std::runtime_error("fastpng: libdeflate could not allocate a compressor");
  return *c;
}

void put32(std::uint8_t* p, std::uint32_t v) {
  p[0] = static_cast<std::uint8_t>(v >> 24);
  p[1] = static_cast<std::uint8_t>(v >> 16);
  p[2] = static_cast<std::uint8_t>(v >> 8);
  p[3] = static_cast<std::uint8_t>(v);
}

// A chunk whose data already sits in out[at + 8 .. at + 8 + n): fills in its length and
// type in front and appends its CRC (over type and data, PNG spec §5.3).
void sealChunk(std::vector<std::uint8_t>& out, std::size_t at, const char type[4], std::size_t n) {
  put32(&out[at], static_cast<std::uint32_t>(n));
  std::memcpy(&out[at + 4], type, 4);
  const std::uint32_t crc = libdeflate_crc32(0, &out[at + 4], 4 + n);
  const std::size_t end = at + 8 + n;
  out.resize(end + 4);
  put32(&out[end], crc);
}

}  // namespace

bool encodeRgb(const Image& img, std::vector<std::uint8_t>& out) {
  const int w = img.width, h = img.height;
  if (w <= 0 || h <= 0 || img.rgba.size() != static_cast<std::size_t>(w) * h * 4)
    throw std::invalid_argument("fastpng::encodeRgb: empty image or wrong rgba size");
  const std::size_t stride = 1 + 3 * static_cast<std::size_t>(w);
  const std::size_t n = stride * static_cast<std::size_t>(h);

  // The scanlines: filter byte 0 (NONE) and RGB. Each pixel is copied as 4 bytes, 3 bytes
  // apart: its A byte is overwritten by the next pixel, the last one's by the next row's
  // filter byte or lands in the 1 byte of slack. Reused per thread: no allocation per frame.
  thread_local std::vector<std::uint8_t> raw;
  raw.resize(n + 1);
  unsigned opaque = 0xFF;
  for (int y = 0; y < h; ++y) {
    std::uint8_t* r = raw.data() + stride * static_cast<std::size_t>(y);
    const std::uint8_t* s = img.rgba.data() + img.offset(0, y);
    *r++ = 0;
    for (int x = 0; x < w; ++x, r += 3, s += 4) {
      std::memcpy(r, s, 4);
      opaque &= s[3];
    }
  }
  if (opaque != 0xFF) return false;

  static constexpr std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  out.resize(8 + 8 + 13);
  std::memcpy(out.data(), kSignature, 8);
  std::uint8_t* ihdr = &out[16];
  put32(ihdr, static_cast<std::uint32_t>(w));
  put32(ihdr + 4, static_cast<std::uint32_t>(h));
  ihdr[8] = 8;   // bit depth
  ihdr[9] = 2;   // colour type RGB
  ihdr[10] = 0;  // compression method: deflate
  ihdr[11] = 0;  // filter method 0 (each row says NONE)
  ihdr[12] = 0;  // no interlace
  sealChunk(out, 8, "IHDR", 13);

  // One IDAT with the whole zlib stream (adler32 included by libdeflate).
  libdeflate_compressor& c = compressor();
  const std::size_t idat = out.size();
  const std::size_t bound = libdeflate_zlib_compress_bound(&c, n);
  out.resize(idat + 8 + bound);
  const std::size_t z = libdeflate_zlib_compress(&c, raw.data(), n, &out[idat + 8], bound);
  if (z == 0) throw std::runtime_error("fastpng: libdeflate output exceeded its own bound");  // cannot happen
  out.resize(idat + 8 + z);
  sealChunk(out, idat, "IDAT", z);

  const std::size_t iend = out.size();
  out.resize(iend + 8);
  sealChunk(out, iend, "IEND", 0);
  return true;
}

}  // namespace formsim::render::fastpng
