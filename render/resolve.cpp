#include "render/resolve.hpp"

#include <algorithm>
#include <cassert>
#include <cstddef>
#include <stdexcept>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace formsim::render {

namespace {

// round(t / 255) for 0 <= t <= 255 · 255, in integers (exact over that range).
inline unsigned div255(unsigned t) { return ((t + 128) + ((t + 128) >> 8)) >> 8; }

inline std::uint8_t over(unsigned c, unsigned a, unsigned bg) {
  return static_cast<std::uint8_t>(std::min(255u, c + div255((255u - a) * bg)));
}

template <int SS>
void resolveGeneric(const std::uint8_t* fb, const Image& bg, Image& out) {
  const int w = out.width, h = out.height;
  const std::size_t fb_w = static_cast<std::size_t>(w) * SS;
  constexpr unsigned n = SS * SS;
  std::vector<unsigned> acc(static_cast<std::size_t>(w) * 4);
  for (int y = 0; y < h; ++y) {
    std::fill(acc.begin(), acc.end(), 0u);
    for (int sy = 0; sy < SS; ++sy) {
      const std::uint8_t* row = fb + (static_cast<std::size_t>(y) * SS + sy) * fb_w * 4;
      for (int x = 0; x < w; ++x) {
        unsigned* a = &acc[static_cast<std::size_t>(x) * 4];
        const std::uint8_t* p = row + static_cast<std::size_t>(x) * SS * 4;
        for (int sx = 0; sx < SS; ++sx)
          for (int ch = 0; ch < 4; ++ch) a[ch] += p[sx * 4 + ch];
      }
    }
    const std::uint8_t* b = bg.rgba.data() + bg.offset(0, y);
    std::uint8_t* o = out.rgba.data() + out.offset(0, y);
    for (int x = 0; x < w; ++x) {
      const unsigned* a = &acc[static_cast<std::size_t>(x) * 4];
      const unsigned alpha = (a[3] + n / 2) / n;
      for (int ch = 0; ch < 3; ++ch) o[4 * x + ch] = over((a[ch] + n / 2) / n, alpha, b[4 * x + ch]);
      o[4 * x + 3] = 255;
    }
  }
}

// The default 2 × 2 case, 4 output pixels per SSE2 step; the scalar tail uses the same
// integer formulas, so both paths give identical bytes.
void resolve2(const std::uint8_t* fb, const Image& bg, Image& out) {
  const int w = out.width, h = out.height;
  const std::size_t fb_stride = static_cast<std::size_t>(w) * 8;
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* a = fb + static_cast<std::size_t>(y) * 2 * fb_stride;
    const std::uint8_t* b = a + fb_stride;
    const std::uint8_t* g = bg.rgba.data() + bg.offset(0, y);
    std::uint8_t* o = out.rgba.data() + out.offset(0, y);
    int x = 0;
#if defined(__SSE2__)
    const __m128i zero = _mm_setzero_si128();
    const __m128i two = _mm_set1_epi16(2);
    const __m128i c128 = _mm_set1_epi16(128);
    const __m128i c255 = _mm_set1_epi16(255);
    // Two output pixels (16-bit lanes C0 C1 C2 A, twice) from 4 pixels of each row.
    auto average = [&](const std::uint8_t* pa, const std::uint8_t* pb) {
      const __m128i va = _mm_loadu_si128(reinterpret_cast<const __m128i*>(pa));
      const __m128i vb = _mm_loadu_si128(reinterpret_cast<const __m128i*>(pb));
      const __m128i lo = _mm_add_epi16(_mm_unpacklo_epi8(va, zero), _mm_unpacklo_epi8(vb, zero));
      const __m128i hi = _mm_add_epi16(_mm_unpackhi_epi8(va, zero), _mm_unpackhi_epi8(vb, zero));
      const __m128i sum = _mm_add_epi16(_mm_unpacklo_epi64(lo, hi), _mm_unpackhi_epi64(lo, hi));
      return _mm_srli_epi16(_mm_add_epi16(sum, two), 2);
    };
    auto composite = [&](__m128i c, __m128i bg16) {
      const __m128i alpha = _mm_shufflehi_epi16(_mm_shufflelo_epi16(c, 0xFF), 0xFF);
      const __m128i t = _mm_add_epi16(_mm_mullo_epi16(_mm_sub_epi16(c255, alpha), bg16), c128);
      const __m128i q = _mm_srli_epi16(_mm_add_epi16(t, _mm_srli_epi16(t, 8)), 8);
      return _mm_add_epi16(c, q);  // alpha lanes: A + (255 − A) = 255
    };
    for (; x + 4 <= w; x += 4) {
      const __m128i vg = _mm_loadu_si128(reinterpret_cast<const __m128i*>(g + 4 * x));
      const __m128i r01 = composite(average(a + 8 * x, b + 8 * x), _mm_unpacklo_epi8(vg, zero));
      const __m128i r23 = composite(average(a + 8 * x + 16, b + 8 * x + 16), _mm_unpackhi_epi8(vg, zero));
      _mm_storeu_si128(reinterpret_cast<__m128i*>(o + 4 * x), _mm_packus_epi16(r01, r23));
    }
#endif
    for (; x < w; ++x) {
      unsigned v[4];
      for (int ch = 0; ch < 4; ++ch)
        v[ch] = (unsigned(a[8 * x + ch]) + a[8 * x + 4 + ch] + b[8 * x + ch] + b[8 * x + 4 + ch] + 2) >> 2;
      for (int ch = 0; ch < 3; ++ch) o[4 * x + ch] = over(v[ch], v[3], g[4 * x + ch]);
      o[4 * x + 3] = 255;
    }
  }
}

}  // namespace

void resolveOver(const std::uint8_t* fb, int ss, const Image& background, Image& out) {
  out.width = background.width;
  out.height = background.height;
  out.rgba.resize(background.rgba.size());
  switch (ss) {
    case 1: resolveGeneric<1>(fb, background, out); break;
    case 2: resolve2(fb, background, out); break;
    case 3: resolveGeneric<3>(fb, background, out); break;
    case 4: resolveGeneric<4>(fb, background, out); break;
    default: throw std::invalid_argument("resolveOver: supersample must be in [1, 4]");
  }
}

}  // namespace formsim::render
