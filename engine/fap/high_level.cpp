#include "fap/high_level.h"

#include <algorithm>

namespace facestyler {
namespace {

FapValues make(std::initializer_list<std::pair<int, float>> entries) {
  FapValues v{};
  for (const auto& [number, value] : entries) v[size_t(number - 1)] = value;
  return v;
}

// Lip shapes in FAP units (MNS/MW), from the MPEG-4 viseme classes.
const std::array<FapValues, 15>& visemes() {
  static const std::array<FapValues, 15> table = {
      FapValues{},                                                                    // 0 none
      make({{4, 120}, {5, 120}, {51, 120}, {52, 120}, {16, 40}, {17, 40}}),           // 1 p, b, m: pressed
      make({{3, 80}, {5, 250}, {52, 220}, {16, -120}, {4, -40}}),                     // 2 f, v: lip to teeth
      make({{3, 160}, {4, -60}, {51, -60}, {44, 150}, {45, 150}}),                    // 3 T, D (th)
      make({{3, 140}, {4, -40}, {51, -40}, {44, 200}}),                               // 4 t, d
      make({{3, 220}, {5, -40}, {52, -40}, {46, 150}}),                               // 5 k, g
      make({{3, 140}, {16, 160}, {17, 160}, {6, -120}, {7, -120}, {53, -120}, {54, -120}}),  // 6 tS, dZ, S
      make({{3, 70}, {6, 80}, {7, 80}, {53, 80}, {54, 80}}),                          // 7 s, z
      make({{3, 160}, {44, 180}}),                                                    // 8 n, l
      make({{3, 130}, {16, 100}, {17, 100}, {6, -80}, {7, -80}, {53, -80}, {54, -80}}),  // 9 r
      make({{3, 480}, {4, -80}, {51, -80}, {5, -60}, {52, -60}, {6, 40}, {7, 40}}),   // 10 A:
      make({{3, 280}, {6, 140}, {7, 140}, {53, 140}, {54, 140}, {4, -40}, {51, -40}}),  // 11 e
      make({{3, 160}, {6, 220}, {7, 220}, {53, 220}, {54, 220}, {12, 40}, {13, 40}}),  // 12 I
      make({{3, 340}, {6, -220}, {7, -220}, {53, -220}, {54, -220}, {16, 160}, {17, 160}}),  // 13 Q
      make({{3, 170}, {6, -300}, {7, -300}, {53, -300}, {54, -300}, {16, 260}, {17, 260}}),  // 14 U
  };
  return table;
}

const std::array<FapValues, 7>& expressions() {
  static const std::array<FapValues, 7> table = {
      FapValues{},
      // 1 joy: corners up and out, cheeks lifted, a squint from below.
      make({{12, 260}, {13, 260}, {59, 260}, {60, 260}, {6, 160}, {7, 160}, {53, 160}, {54, 160}, {41, 200}, {42, 200},
            {21, 180}, {22, 180}, {31, 40}, {32, 40}, {3, 60}}),
      // 2 sadness: corners down, inner brows up, lids heavy.
      make({{12, -200}, {13, -200}, {59, -200}, {60, -200}, {31, 260}, {32, 260}, {35, -120}, {36, -120}, {19, 200},
            {20, 200}, {37, 40}, {38, 40}, {5, 60}, {52, 60}}),
      // 3 anger: brows down and together, lips pressed, nostrils wide.
      make({{31, -300}, {32, -300}, {33, -180}, {34, -180}, {37, 200}, {38, 200}, {19, -80}, {20, -80}, {4, 80},
            {5, 80}, {51, 80}, {52, 80}, {6, -80}, {7, -80}, {61, 120}, {62, 120}}),
      // 4 fear: brows up (inner most), eyes wide, mouth open and stretched.
      make({{31, 320}, {32, 320}, {33, 220}, {34, 220}, {35, 120}, {36, 120}, {19, -220}, {20, -220}, {3, 200},
            {6, 180}, {7, 180}, {53, 180}, {54, 180}}),
      // 5 disgust: upper lip raised, nose wrinkled, brows lowered.
      make({{4, -220}, {51, -220}, {8, -180}, {9, -180}, {55, -180}, {56, -180}, {63, 160}, {61, 120}, {62, 120},
            {31, -120}, {32, -120}, {21, 140}, {22, 140}, {12, -100}, {13, -100}}),
      // 6 surprise: brows high, eyes wide, jaw dropped.
      make({{31, 380}, {32, 380}, {33, 400}, {34, 400}, {35, 340}, {36, 340}, {19, -240}, {20, -240}, {3, 460},
            {6, -80}, {7, -80}, {53, -80}, {54, -80}}),
  };
  return table;
}

}  // namespace

const FapValues& visemeFaps(int viseme) { return visemes()[size_t(std::clamp(viseme, 0, 14))]; }
const FapValues& expressionFaps(int expression) { return expressions()[size_t(std::clamp(expression, 0, 6))]; }

std::string_view visemeName(int v) {
  static constexpr std::string_view names[] = {"none", "p,b,m", "f,v", "T,D", "t,d", "k,g", "tS,dZ,S", "s,z",
                                               "n,l",  "r",     "A:",  "e",   "I",   "Q",   "U"};
  return names[std::clamp(v, 0, 14)];
}

std::string_view expressionName(int e) {
  static constexpr std::string_view names[] = {"neutral", "joy", "sadness", "anger", "fear", "disgust", "surprise"};
  return names[std::clamp(e, 0, 6)];
}

FapValues expandFrame(const FapFrame& frame, FapValues& lowLevel) {
  for (size_t k = 2; k < kFapCount; ++k)
    if (frame.mask[k]) lowLevel[k] = float(frame.value[k]);
  FapValues out = lowLevel;
  if (frame.mask[0] && frame.viseme.defined) {
    const float a = std::clamp(float(frame.viseme.blend) / 63.0f, 0.0f, 1.0f);
    const FapValues& v1 = visemeFaps(frame.viseme.select1);
    const FapValues& v2 = visemeFaps(frame.viseme.select2);
    for (size_t k = 2; k < kFapCount; ++k) out[k] += a * v1[k] + (1.0f - a) * v2[k];
  }
  if (frame.mask[1] && frame.expression.defined) {
    const float i1 = std::clamp(float(frame.expression.intensity1) / 63.0f, 0.0f, 1.0f);
    const float i2 = std::clamp(float(frame.expression.intensity2) / 63.0f, 0.0f, 1.0f);
    const FapValues& e1 = expressionFaps(frame.expression.select1);
    const FapValues& e2 = expressionFaps(frame.expression.select2);
    for (size_t k = 2; k < kFapCount; ++k) out[k] += i1 * e1[k] + i2 * e2[k];
  }
  return out;
}

}  // namespace facestyler
