#include "image/tiny_text.h"

#include <algorithm>

namespace facestyler {
namespace {

// 15 bits a glyph, rows top to bottom, 3 bits a row (msb = left): 0-9, 'x', '.', '/'.
constexpr std::array<uint16_t, 13> kGlyphs = {0x7B6F, 0x2C97, 0x73E7, 0x73CF, 0x5BC9, 0x79CF, 0x79EF,
                                              0x7249, 0x7BEF, 0x7BCF, 0x5AAD, 0x0002, 0x12A4};

int glyphIndex(char ch) {
  if (ch >= '0' && ch <= '9') return ch - '0';
  if (ch == 'x') return 10;
  if (ch == '.') return 11;
  if (ch == '/') return 12;
  return -1;
}

}  // namespace

void drawTinyText(Image8& img, int x, int y, std::string_view text, int scale, std::array<uint8_t, 3> color) {
  for (char ch : text) {
    if (const int index = glyphIndex(ch); index >= 0) {
      const uint16_t bits = kGlyphs[size_t(index)];
      for (int r = 0; r < 5; ++r)
        for (int c = 0; c < 3; ++c) {
          if (!(bits & (1 << (14 - (r * 3 + c))))) continue;
          for (int dy = 0; dy < scale; ++dy)
            for (int dx = 0; dx < scale; ++dx) {
              const int px = x + c * scale + dx, py = y + r * scale + dy;
              if (px < 0 || py < 0 || px >= img.width || py >= img.height) continue;
              uint8_t* p = img.at(px, py);
              std::copy_n(color.data(), 3, p);
              p[3] = 255;
            }
        }
    }
    x += 4 * scale;
  }
}

}  // namespace facestyler
