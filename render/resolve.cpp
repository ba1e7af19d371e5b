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
void resolveGeneric(const FramebufferView& fb, const Image& bg, Image& out, const PixelRect& r) {
  constexpr unsigned n = SS * SS;
  const auto w = static_cast<std::size_t>(r.x1 - r.x0);
  std::vector<unsigned> acc(w * 4);
  for (int y = r.y0; y < r.y1; ++y) {
    std::fill(acc.begin(), acc.end(), 0u);
    for (int sy = 0; sy < SS; ++sy) {
      const std::uint8_t* row = fb.at(r.x0 * SS, y * SS + sy);
      for (std::size_t x = 0; x < w; ++x) {
        unsigned* a = &acc[x * 4];
        const std::uint8_t* p = row + x * SS * 4;
        for (int sx = 0; sx < SS; ++sx)
          for (int ch = 0; ch < 4; ++ch) a[ch] += p[sx * 4 + ch];
      }
    }
    const std::uint8_t* b = bg.rgba.data() + bg.offset(r.x0, y);
    std::uint8_t* o = out.rgba.data() + out.offset(r.x0, y);
    for (std::size_t x = 0; x < w; ++x) {
      const unsigned* a = &acc[x * 4];
      const unsigned alpha = (a[3] + n / 2) / n;
      for (int ch = 0; ch < 3; ++ch) o[4 * x + ch] = over((a[ch] + n / 2) / n, alpha, b[4 * x + ch]);
      o[4 * x + 3] = 255;
    }
  }
}

// The default 2 × 2 case, 4 output pixels per SSE2 step; the scalar tail uses the same
// integer formulas, so both paths give identical bytes.
void resolve2(const FramebufferView& fb, const Image& bg, Image& out, const PixelRect& r) {
  const int w = r.x1 - r.x0;  // pointers and x below are relative to the region's left edge
  for (int y = r.y0; y < r.y1; ++y) {
    const std::uint8_t* a = fb.at(2 * r.x0, 2 * y);
    const std::uint8_t* b = fb.at(2 * r.x0, 2 * y + 1);
    const std::uint8_t* g = bg.rgba.data() + bg.offset(r.x0, y);
    std::uint8_t* o = out.rgba.data() + out.offset(r.x0, y);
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
  const FramebufferView view{fb, static_cast<std::ptrdiff_t>(background.width) * ss * 4, 0, 0};
  resolveOver(view, ss, background, out, {{0, 0, background.width, background.height}});
}

void resolveOver(const FramebufferView& fb, int ss, const Image& background, Image& out,
                 const std::vector<PixelRect>& regions) {
  out.width = background.width;
  out.height = background.height;
  out.rgba = background.rgba;  // same size every frame: no reallocation
  resolveRegions(fb, ss, background, out, regions);
}

void resolveRegions(const FramebufferView& fb, int ss, const Image& background, Image& out,
                    const std::vector<PixelRect>& regions) {
  if (ss < 1 || ss > 4) throw std::invalid_argument("resolveOver: supersample must be in [1, 4]");
  if (out.width != background.width || out.height != background.height || out.rgba.size() != background.rgba.size())
    throw std::invalid_argument("resolveRegions: out must have the background's size");
  for (PixelRect r : regions) {
    r.x0 = std::max(r.x0, 0);
    r.y0 = std::max(r.y0, 0);
    r.x1 = std::min(r.x1, out.width);
    r.y1 = std::min(r.y1, out.height);
    if (r.x0 >= r.x1 || r.y0 >= r.y1) continue;
    switch (ss) {
      case 1: resolveGeneric<1>(fb, background, out, r); break;
      case 2: resolve2(fb, background, out, r); break;
      case 3: resolveGeneric<3>(fb, background, out, r); break;
      default: resolveGeneric<4>(fb, background, out, r); break;
    }
  }
}

}  // namespace formsim::render
