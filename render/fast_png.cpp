#include "render/fast_png.hpp"

#include <zlib.h>  // crc32 only

#include <algorithm>
#include <array>
#include <cstring>
#include <stdexcept>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace formsim::render::fastpng {

namespace {

constexpr int kMaxMatch = 258;
constexpr int kMinMatch = 4;       // shorter matches are coded as literals
constexpr int kRowsPerBlock = 16;  // one deflate block (own Huffman codes) per 16 rows
constexpr int kLitLenSymbols = 286, kDistSymbols = 30, kCodeLenSymbols = 19;

// Length 3..258 -> deflate symbol 257..285, extra bits and their value.
struct LengthCode {
  std::uint16_t symbol;
  std::uint8_t extra_bits;
  std::uint16_t extra;
};
const std::array<LengthCode, kMaxMatch + 1>& lengthCodes() {
  static const auto table = [] {
    static constexpr int base[29] = {3,  4,  5,  6,  7,  8,  9,  10, 11,  13,  15,  17,  19,  23, 27,
                                     31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
    static constexpr int extra[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                      2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
    std::array<LengthCode, kMaxMatch + 1> t{};
    for (int code = 0; code < 29; ++code) {
      const int last = code == 28 ? 258 : base[code + 1] - 1;
      for (int len = base[code]; len <= last && len <= kMaxMatch; ++len)
        t[static_cast<std::size_t>(len)] = {static_cast<std::uint16_t>(257 + code),
                                            static_cast<std::uint8_t>(extra[code]),
                                            static_cast<std::uint16_t>(len - base[code])};
    }
    return t;
  }();
  return table;
}

struct DistCode {
  int code = 0, extra_bits = 0, extra = 0;
};
DistCode distCode(int dist) {  // 1..32768
  static constexpr int base[30] = {1,    2,    3,    4,    5,    7,     9,     13,    17,  25,
                                   33,   49,   65,   97,   129,  193,   257,   385,   513, 769,
                                   1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577};
  // zlib's d_code: codes 0-3 are distances 1-4, then two codes per power of two.
  const unsigned d = static_cast<unsigned>(dist - 1);
  int code = static_cast<int>(d);
  if (d >= 4) {
    const int b = 31 - __builtin_clz(d);  // floor(log2 d) >= 2
    code = 2 * b + static_cast<int>((d >> (b - 1)) & 1u);
  }
  const int extra_bits = code < 4 ? 0 : code / 2 - 1;
  return {code, extra_bits, dist - base[code]};
}

// Code lengths (<= max_bits) of a Huffman code for `freq`; symbols with frequency 0 get
// length 0. At least two symbols must have a non-zero frequency. Length limiting as in
// miniz (tdefl_huffman_enforce_max_code_size); ties are broken by symbol index, so the
// result is deterministic.
void huffmanLengths(const std::uint32_t* freq, int n, int max_bits, std::uint8_t* lengths) {
  std::array<std::pair<std::uint32_t, int>, kLitLenSymbols> syms{};
  int m = 0;
  for (int s = 0; s < n; ++s) {
    lengths[s] = 0;
    if (freq[s] != 0) syms[static_cast<std::size_t>(m++)] = {freq[s], s};
  }
  std::sort(syms.begin(), syms.begin() + m);
  // Two-queue Huffman construction: leaves 0..m-1 (sorted), internal nodes m.. in the
  // order made (their weights do not decrease).
  std::array<std::uint64_t, 2 * kLitLenSymbols> weight{};
  std::array<int, 2 * kLitLenSymbols> parent{};
  for (int i = 0; i < m; ++i) weight[static_cast<std::size_t>(i)] = syms[static_cast<std::size_t>(i)].first;
  int leaf = 0, node = m, next = m;
  auto take = [&] {
    if (leaf < m && (node >= next || weight[static_cast<std::size_t>(leaf)] <= weight[static_cast<std::size_t>(node)]))
      return leaf++;
    return node++;
  };
  for (int k = 0; k < m - 1; ++k) {
    const int a = take(), b = take();
    weight[static_cast<std::size_t>(next)] = weight[static_cast<std::size_t>(a)] + weight[static_cast<std::size_t>(b)];
    parent[static_cast<std::size_t>(a)] = parent[static_cast<std::size_t>(b)] = next;
    ++next;
  }
  // Depths: the root is next - 1; parents come after their children.
  std::array<int, 2 * kLitLenSymbols> depth{};
  depth[static_cast<std::size_t>(next - 1)] = 0;
  for (int i = next - 2; i >= 0; --i)
    depth[static_cast<std::size_t>(i)] = depth[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])] + 1;
  std::array<int, 64> count{};
  for (int i = 0; i < m; ++i) ++count[static_cast<std::size_t>(std::min(depth[static_cast<std::size_t>(i)], 63))];
  for (int d = max_bits + 1; d < 64; ++d) {
    count[static_cast<std::size_t>(max_bits)] += count[static_cast<std::size_t>(d)];
    count[static_cast<std::size_t>(d)] = 0;
  }
  std::uint64_t total = 0;
  for (int d = max_bits; d > 0; --d) total += static_cast<std::uint64_t>(count[static_cast<std::size_t>(d)]) << (max_bits - d);
  while (total != (std::uint64_t{1} << max_bits)) {
    --count[static_cast<std::size_t>(max_bits)];
    for (int d = max_bits - 1; d > 0; --d) {
      if (count[static_cast<std::size_t>(d)] != 0) {
        --count[static_cast<std::size_t>(d)];
        count[static_cast<std::size_t>(d + 1)] += 2;
        break;
      }
    }
    --total;
  }
  // The most frequent symbols (at the end of syms) get the shortest codes.
  int j = m;
  for (int d = 1; d <= max_bits; ++d)
    for (int c = count[static_cast<std::size_t>(d)]; c > 0; --c)
      lengths[syms[static_cast<std::size_t>(--j)].second] = static_cast<std::uint8_t>(d);
}

// Canonical codes, bit-reversed for deflate's LSB-first packing.
void canonicalCodes(const std::uint8_t* lengths, int n, std::uint16_t* codes) {
  std::array<int, 16> bl_count{};
  for (int s = 0; s < n; ++s) ++bl_count[lengths[s]];
  bl_count[0] = 0;
  std::array<int, 16> next_code{};
  int code = 0;
  for (int bits = 1; bits < 16; ++bits) {
    code = (code + bl_count[static_cast<std::size_t>(bits - 1)]) << 1;
    next_code[static_cast<std::size_t>(bits)] = code;
  }
  for (int s = 0; s < n; ++s) {
    const int len = lengths[s];
    if (len == 0) { codes[s] = 0; continue; }
    int c = next_code[static_cast<std::size_t>(len)]++;
    int r = 0;
    for (int b = 0; b < len; ++b) { r = (r << 1) | (c & 1); c >>= 1; }
    codes[s] = static_cast<std::uint16_t>(r);
  }
}

// LSB-first bit packing into a byte vector that the caller keeps large enough.
struct BitWriter {
  std::uint8_t* p;
  std::uint64_t acc = 0;
  int n = 0;
  void put(std::uint32_t v, int bits) {
    acc |= static_cast<std::uint64_t>(v) << n;
    n += bits;
    if (n >= 32) {
      const auto w = static_cast<std::uint32_t>(acc);
      p[0] = static_cast<std::uint8_t>(w);
      p[1] = static_cast<std::uint8_t>(w >> 8);
      p[2] = static_cast<std::uint8_t>(w >> 16);
      p[3] = static_cast<std::uint8_t>(w >> 24);
      p += 4;
      acc >>= 32;
      n -= 32;
    }
  }
  void flushBytes() {  // pads the last byte with zeros
    while (n > 0) {
      *p++ = static_cast<std::uint8_t>(acc);
      acc >>= 8;
      n -= 8;
    }
    n = 0;
    acc = 0;
  }
};

inline unsigned matchLength(const std::uint8_t* a, const std::uint8_t* b, unsigned limit) {
  unsigned n = 0;
#if defined(__SSE2__)
  while (n + 16 <= limit) {
    const __m128i x = _mm_loadu_si128(reinterpret_cast<const __m128i*>(a + n));
    const __m128i y = _mm_loadu_si128(reinterpret_cast<const __m128i*>(b + n));
    const unsigned ne = ~static_cast<unsigned>(_mm_movemask_epi8(_mm_cmpeq_epi8(x, y))) & 0xFFFFu;
    if (ne != 0) return n + static_cast<unsigned>(__builtin_ctz(ne));
    n += 16;
  }
#endif
  while (n + 8 <= limit) {
    std::uint64_t x, y;
    std::memcpy(&x, a + n, 8);
    std::memcpy(&y, b + n, 8);
    if (const std::uint64_t z = x ^ y; z != 0) return n + (static_cast<unsigned>(__builtin_ctzll(z)) >> 3);
    n += 8;
  }
  while (n < limit && a[n] == b[n]) ++n;
  return n;
}

// Adler-32 of p[0, n) continuing from `adler` (zlib's adler32 is byte-serial: 1.5 ms of a
// 1280x720 frame). Same value as zlib's; SSE2 over 16-byte blocks, sums reduced every
// 5552 bytes (zlib's NMAX) so that no 32-bit lane overflows.
std::uint32_t adler32Fast(std::uint32_t adler, const std::uint8_t* p, std::size_t n) {
  constexpr std::uint32_t kMod = 65521;
  std::uint64_t s1 = adler & 0xFFFF, s2 = adler >> 16;
#if defined(__SSE2__)
  const __m128i zero = _mm_setzero_si128();
  const __m128i w_lo = _mm_setr_epi16(16, 15, 14, 13, 12, 11, 10, 9);
  const __m128i w_hi = _mm_setr_epi16(8, 7, 6, 5, 4, 3, 2, 1);
  auto sum32 = [](__m128i v) {
    alignas(16) std::uint32_t lanes[4];
    _mm_store_si128(reinterpret_cast<__m128i*>(lanes), v);
    return std::uint64_t{lanes[0]} + lanes[1] + lanes[2] + lanes[3];
  };
  while (n >= 16) {
    const std::size_t chunk = std::min<std::size_t>(n, 5552) & ~std::size_t{15};
    __m128i v1 = zero, v2 = zero, vp = zero;
    for (std::size_t k = 0; k < chunk; k += 16) {
      const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + k));
      vp = _mm_add_epi32(vp, v1);  // sum of the bytes before this block (per lane)
      v1 = _mm_add_epi32(v1, _mm_sad_epu8(v, zero));
      v2 = _mm_add_epi32(v2, _mm_add_epi32(_mm_madd_epi16(_mm_unpacklo_epi8(v, zero), w_lo),
                                           _mm_madd_epi16(_mm_unpackhi_epi8(v, zero), w_hi)));
    }
    s2 = (s2 + s1 * chunk + 16 * sum32(vp) + sum32(v2)) % kMod;
    s1 = (s1 + sum32(v1)) % kMod;
    p += chunk;
    n -= chunk;
  }
#endif
  while (n > 0) {
    const std::size_t chunk = std::min<std::size_t>(n, 5552);
    for (std::size_t k = 0; k < chunk; ++k) {
      s1 += p[k];
      s2 += s1;
    }
    s1 %= kMod;
    s2 %= kMod;
    p += chunk;
    n -= chunk;
  }
  return static_cast<std::uint32_t>(s2 << 16 | s1);
}

// Token: a literal byte (< 256) or kMatch | length << 16 | distance.
constexpr std::uint32_t kMatch = 0x80000000u;

constexpr int kHashBits = 14;  // 16 Ki entries (64 KiB): fits the L2 cache beside the rows
constexpr std::uint32_t kNoPosition = 0xFFFFFFFFu;

struct Scratch {
  std::vector<std::uint8_t> raw;  // filter byte 0 + RGB per row
  std::vector<std::uint32_t> tokens;
  std::vector<std::uint32_t> last;  // last position of each hashed 4-byte string
};

void put32(std::vector<std::uint8_t>& out, std::size_t at, std::uint32_t v) {
  out[at] = static_cast<std::uint8_t>(v >> 24);
  out[at + 1] = static_cast<std::uint8_t>(v >> 16);
  out[at + 2] = static_cast<std::uint8_t>(v >> 8);
  out[at + 3] = static_cast<std::uint8_t>(v);
}

void appendChunk(std::vector<std::uint8_t>& out, const char type[4], const std::uint8_t* data, std::size_t n) {
  const std::size_t at = out.size();
  out.resize(at + 12 + n);
  put32(out, at, static_cast<std::uint32_t>(n));
  std::memcpy(&out[at + 4], type, 4);
  if (n != 0) std::memcpy(&out[at + 8], data, n);
  const uLong crc = crc32(crc32(0L, nullptr, 0), &out[at + 4], static_cast<uInt>(n + 4));
  put32(out, at + 8 + n, static_cast<std::uint32_t>(crc));
}

// Writes one dynamic-Huffman deflate block of `tokens` (plus end-of-block).
void writeBlock(BitWriter& bw, const std::vector<std::uint32_t>& tokens, int dist_row, bool final) {
  const auto& lc = lengthCodes();
  const DistCode d_left = distCode(3), d_up = distCode(dist_row);  // the usual ones
  auto dcode = [&](std::uint32_t dist) {
    return dist == 3 ? d_left : dist == static_cast<std::uint32_t>(dist_row) ? d_up : distCode(static_cast<int>(dist));
  };
  std::array<std::uint32_t, kLitLenSymbols> lit_freq{};
  std::array<std::uint32_t, kDistSymbols> dist_freq{};
  for (const std::uint32_t t : tokens) {
    if (t & kMatch) {
      ++lit_freq[lc[(t >> 16) & 0x1FF].symbol];
      ++dist_freq[static_cast<std::size_t>(dcode(t & 0xFFFF).code)];
    } else {
      ++lit_freq[t];
    }
  }
  lit_freq[256] = 1;  // end of block
  // Every code must be complete for inflate: give it at least two symbols.
  if (std::count_if(lit_freq.begin(), lit_freq.end(), [](std::uint32_t f) { return f != 0; }) < 2)
    ++lit_freq[lit_freq[0] == 0 ? 0 : 1];
  while (std::count_if(dist_freq.begin(), dist_freq.end(), [](std::uint32_t f) { return f != 0; }) < 2)
    ++dist_freq[dist_freq[0] == 0 ? 0 : 1];

  std::array<std::uint8_t, kLitLenSymbols> lit_len{};
  std::array<std::uint8_t, kDistSymbols> dist_len{};
  huffmanLengths(lit_freq.data(), kLitLenSymbols, 15, lit_len.data());
  huffmanLengths(dist_freq.data(), kDistSymbols, 15, dist_len.data());
  std::array<std::uint16_t, kLitLenSymbols> lit_code{};
  std::array<std::uint16_t, kDistSymbols> dist_code{};
  canonicalCodes(lit_len.data(), kLitLenSymbols, lit_code.data());
  canonicalCodes(dist_len.data(), kDistSymbols, dist_code.data());

  int hlit = kLitLenSymbols;
  while (hlit > 257 && lit_len[static_cast<std::size_t>(hlit - 1)] == 0) --hlit;
  int hdist = kDistSymbols;
  while (hdist > 1 && dist_len[static_cast<std::size_t>(hdist - 1)] == 0) --hdist;

  // Run-length code of the concatenated code lengths (symbols 0..15, 16, 17, 18).
  std::array<std::uint8_t, kLitLenSymbols + kDistSymbols> all{};
  std::copy_n(lit_len.begin(), hlit, all.begin());
  std::copy_n(dist_len.begin(), hdist, all.begin() + hlit);
  const int total = hlit + hdist;
  struct Rle { std::uint8_t sym, extra; };
  std::array<Rle, kLitLenSymbols + kDistSymbols> rle{};
  int nr = 0;
  std::array<std::uint32_t, kCodeLenSymbols> cl_freq{};
  for (int i = 0; i < total;) {
    const std::uint8_t v = all[static_cast<std::size_t>(i)];
    int run = 1;
    while (i + run < total && all[static_cast<std::size_t>(i + run)] == v) ++run;
    if (v == 0) {
      int left = run;
      while (left >= 11) { const int k = std::min(left, 138); rle[static_cast<std::size_t>(nr++)] = {18, static_cast<std::uint8_t>(k - 11)}; ++cl_freq[18]; left -= k; }
      if (left >= 3) { rle[static_cast<std::size_t>(nr++)] = {17, static_cast<std::uint8_t>(left - 3)}; ++cl_freq[17]; left = 0; }
      while (left-- > 0) { rle[static_cast<std::size_t>(nr++)] = {0, 0}; ++cl_freq[0]; }
    } else {
      rle[static_cast<std::size_t>(nr++)] = {v, 0};
      ++cl_freq[v];
      int left = run - 1;
      while (left >= 3) { const int k = std::min(left, 6); rle[static_cast<std::size_t>(nr++)] = {16, static_cast<std::uint8_t>(k - 3)}; ++cl_freq[16]; left -= k; }
      while (left-- > 0) { rle[static_cast<std::size_t>(nr++)] = {v, 0}; ++cl_freq[v]; }
    }
    i += run;
  }
  while (std::count_if(cl_freq.begin(), cl_freq.end(), [](std::uint32_t f) { return f != 0; }) < 2)
    ++cl_freq[cl_freq[0] == 0 ? 0 : 1];
  std::array<std::uint8_t, kCodeLenSymbols> cl_len{};
  std::array<std::uint16_t, kCodeLenSymbols> cl_code{};
  huffmanLengths(cl_freq.data(), kCodeLenSymbols, 7, cl_len.data());
  canonicalCodes(cl_len.data(), kCodeLenSymbols, cl_code.data());
  static constexpr int kOrder[kCodeLenSymbols] = {16, 17, 18, 0, 8, 7, 9, 6, 10, 5, 11, 4, 12, 3, 13, 2, 14, 1, 15};
  int hclen = kCodeLenSymbols;
  while (hclen > 4 && cl_len[static_cast<std::size_t>(kOrder[hclen - 1])] == 0) --hclen;

  bw.put(final ? 1u : 0u, 1);
  bw.put(2, 2);  // dynamic Huffman codes
  bw.put(static_cast<std::uint32_t>(hlit - 257), 5);
  bw.put(static_cast<std::uint32_t>(hdist - 1), 5);
  bw.put(static_cast<std::uint32_t>(hclen - 4), 4);
  for (int i = 0; i < hclen; ++i) bw.put(cl_len[static_cast<std::size_t>(kOrder[i])], 3);
  for (int i = 0; i < nr; ++i) {
    const Rle r = rle[static_cast<std::size_t>(i)];
    bw.put(cl_code[r.sym], cl_len[r.sym]);
    if (r.sym == 16) bw.put(r.extra, 2);
    else if (r.sym == 17) bw.put(r.extra, 3);
    else if (r.sym == 18) bw.put(r.extra, 7);
  }

  for (const std::uint32_t t : tokens) {
    if (t & kMatch) {
      const LengthCode& l = lc[(t >> 16) & 0x1FF];
      bw.put(lit_code[l.symbol], lit_len[l.symbol]);
      if (l.extra_bits != 0) bw.put(l.extra, l.extra_bits);
      const DistCode d = dcode(t & 0xFFFF);
      bw.put(dist_code[static_cast<std::size_t>(d.code)], dist_len[static_cast<std::size_t>(d.code)]);
      if (d.extra_bits != 0) bw.put(static_cast<std::uint32_t>(d.extra), d.extra_bits);
    } else {
      bw.put(lit_code[t], lit_len[t]);
    }
  }
  bw.put(lit_code[256], lit_len[256]);
}

}  // namespace

bool encodeRgb(const Image& img, std::vector<std::uint8_t>& out) {
  const int w = img.width, h = img.height;
  if (w <= 0 || h <= 0 || img.rgba.size() != static_cast<std::size_t>(w) * h * 4)
    throw std::invalid_argument("fastpng::encodeRgb: empty image or wrong rgba size");
  const std::size_t stride = 1 + 3 * static_cast<std::size_t>(w);
  // Distances beyond deflate's 32 KiB window: only the left neighbour is matched then.
  const bool match_up = stride <= 32768;

  thread_local Scratch scratch;
  std::vector<std::uint8_t>& raw = scratch.raw;
  // Each pixel is copied as 4 bytes, 3 bytes apart: its A byte is overwritten by the next
  // pixel, the last one's by the next row's filter byte or lands in the 1 byte of slack.
  raw.resize(stride * static_cast<std::size_t>(h) + 1);
  unsigned opaque = 0xFF;
  for (int y = 0; y < h; ++y) {
    std::uint8_t* r = raw.data() + stride * static_cast<std::size_t>(y);
    const std::uint8_t* s = img.rgba.data() + img.offset(0, y);
    *r++ = 0;  // filter type NONE
    for (int x = 0; x < w; ++x, r += 3, s += 4) {
      std::memcpy(r, s, 4);
      opaque &= s[3];
    }
  }
  if (opaque != 0xFF) return false;

  static constexpr std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  out.resize(8);
  std::memcpy(out.data(), kSignature, 8);
  std::uint8_t ihdr[13] = {};
  for (int k = 0; k < 4; ++k) {
    ihdr[k] = static_cast<std::uint8_t>(static_cast<std::uint32_t>(w) >> (24 - 8 * k));
    ihdr[4 + k] = static_cast<std::uint8_t>(static_cast<std::uint32_t>(h) >> (24 - 8 * k));
  }
  ihdr[8] = 8;  // bit depth
  ihdr[9] = 2;  // colour type RGB; compression, filter and interlace methods 0
  appendChunk(out, "IHDR", ihdr, sizeof ihdr);

  // IDAT: length and type now, the zlib stream, then the length is patched and the CRC added.
  const std::size_t idat = out.size();
  out.resize(idat + 8);
  std::memcpy(&out[idat + 4], "IDAT", 4);
  out.push_back(0x78);  // zlib header: deflate, 32 KiB window
  out.push_back(0x01);  // no dictionary, "fastest" level; (0x78 · 256 + 0x01) % 31 == 0

  std::vector<std::uint32_t>& tokens = scratch.tokens;
  std::vector<std::uint32_t>& last = scratch.last;
  last.assign(std::size_t{1} << kHashBits, kNoPosition);
  const std::size_t n = stride * static_cast<std::size_t>(h);
  const std::uint8_t* d = raw.data();
  const auto dist_row = static_cast<unsigned>(stride);
  std::size_t pos = out.size();
  std::uint64_t acc = 0;
  int acc_bits = 0;
  for (int row0 = 0; row0 < h; row0 += kRowsPerBlock) {
    const std::size_t begin = stride * static_cast<std::size_t>(row0);
    const std::size_t end = std::min(n, stride * static_cast<std::size_t>(row0 + kRowsPerBlock));
    tokens.clear();
    for (std::size_t i = begin; i < end;) {
      const auto limit = static_cast<unsigned>(std::min<std::size_t>(kMaxMatch, end - i));
      unsigned best = 0, dist = 0;
      auto consider = [&](unsigned back) {
        if (i < back) return;
        const unsigned len = matchLength(d + i, d + i - back, limit);
        if (len > best) { best = len; dist = back; }
      };
      consider(3);  // the pixel to the left
      if (match_up && best < limit) consider(dist_row);  // the pixel above
      if (best < 32 && i + 4 <= n) {  // the last place these 4 bytes were seen
        std::uint32_t key;
        std::memcpy(&key, d + i, 4);
        std::uint32_t& slot = last[(key * 2654435761u) >> (32 - kHashBits)];
        const std::uint32_t at = slot;
        slot = static_cast<std::uint32_t>(i);
        if (at != kNoPosition && i - at <= 32768) {
          const unsigned len = matchLength(d + i, d + at, limit);
          if (len > best) { best = len; dist = static_cast<unsigned>(i - at); }
        }
      }
      if (best >= kMinMatch) {
        tokens.push_back(kMatch | (best << 16) | dist);
        i += best;
      } else {
        tokens.push_back(d[i]);
        ++i;
      }
    }
    // Worst case per token: 15 + 5 + 15 + 13 bits; plus the block header.
    out.resize(pos + tokens.size() * 6 + 1024);
    BitWriter bw{out.data() + pos, acc, acc_bits};
    writeBlock(bw, tokens, static_cast<int>(dist_row), row0 + kRowsPerBlock >= h);
    pos = static_cast<std::size_t>(bw.p - out.data());
    acc = bw.acc;
    acc_bits = bw.n;
  }
  {
    out.resize(pos + 16);
    BitWriter bw{out.data() + pos, acc, acc_bits};
    bw.flushBytes();
    pos = static_cast<std::size_t>(bw.p - out.data());
  }
  out.resize(pos + 4);
  put32(out, pos, adler32Fast(1, d, n));
  const std::size_t idat_len = out.size() - idat - 8;
  put32(out, idat, static_cast<std::uint32_t>(idat_len));
  const uLong crc = crc32(crc32(0L, nullptr, 0), &out[idat + 4], static_cast<uInt>(idat_len + 4));
  const std::size_t at = out.size();
  out.resize(at + 4);
  put32(out, at, static_cast<std::uint32_t>(crc));
  appendChunk(out, "IEND", nullptr, 0);
  return true;
}

}  // namespace formsim::render::fastpng
