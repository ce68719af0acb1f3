// Every rejection of a malformed text file names the file, the line and what
// was wrong: each parser (FAP, FDP, FSP, VRML hair) gets a valid file mutated
// token by token (replaced with garbage, dropped, doubled, the file cut after
// it), and every mutation it refuses must say "<file>:<line>: <what>" with a
// line of the file. So does a generic head's semantic JSON. Image files, which
// have no lines, are cut short and overwritten at many places, and every
// refusal must name the file.
#include "core/error.h"
#include "core/quote.h"
#include "fap/fap_file.h"
#include "project/vrml.h"
#include "project/semantics_file.h"
#include "image/image_io.h"
#include "mesh/triangle_mesh.h"
#include "project/project.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <unistd.h>
#include <functional>
#include <regex>
#include <string>

using namespace facestyler;

namespace {

struct TokenAt {
  size_t begin, end;
  int line;
};

std::vector<TokenAt> tokensOf(const std::string& text) {
  std::vector<TokenAt> out;
  int line = 1;
  for (size_t i = 0; i < text.size();) {
    if (text[i] == '\n') {
      ++line;
      ++i;
      continue;
    }
    if (std::isspace(static_cast<unsigned char>(text[i]))) {
      ++i;
      continue;
    }
    size_t j = i;
    while (j < text.size() && !std::isspace(static_cast<unsigned char>(text[j]))) ++j;
    out.push_back({i, j, line});
    i = j;
  }
  return out;
}

struct Tally {
  int rejected = 0, accepted = 0;
};

// Mutates `valid` at up to `samples` tokens spread over the file, four ways each.
Tally checkMessages(const std::string& valid, const std::string& name,
                    const std::function<void(const std::string&)>& parse, size_t samples = 40) {
  const std::vector<TokenAt> tokens = tokensOf(valid);
  const std::regex located(std::regex_replace(name, std::regex(R"([.])"), R"(\.)") + R"(:([0-9]+): \S)");
  Tally tally;
  const size_t step = std::max<size_t>(1, tokens.size() / samples);
  for (size_t k = 0; k < tokens.size(); k += step) {
    const TokenAt& t = tokens[k];
    const std::string token = valid.substr(t.begin, t.end - t.begin);
    const std::pair<const char*, std::string> mutations[] = {
        {"replaced", valid.substr(0, t.begin) + "@x!" + valid.substr(t.end)},
        {"dropped", valid.substr(0, t.begin) + valid.substr(t.end)},
        {"doubled", valid.substr(0, t.end) + " " + token + valid.substr(t.end)},
        {"cut after", valid.substr(0, t.end)},
    };
    for (const auto& [how, text] : mutations) {
      try {
        parse(text);
        ++tally.accepted;
      } catch (const Error& e) {
        ++tally.rejected;
        const std::string m = e.what();
        std::smatch match;
        if (!std::regex_search(m, match, located)) {
          ADD_FAILURE() << name << ": token " << k << " ('" << token << "', line " << t.line << ") " << how
                        << ": the message does not say '" << name << ":LINE: what': " << m;
          continue;
        }
        // A line of the file (the construct the mutation broke may start earlier; it cannot be later than the file).
        const int line = std::stoi(match[1]);
        const int lines = 1 + int(std::count(text.begin(), text.end(), '\n'));
        EXPECT_TRUE(line >= 1 && line <= lines)
            << how << " token " << k << ": line " << line << " of " << lines << ": " << m;
      } catch (const std::exception& e) {
        ADD_FAILURE() << name << ": not a facestyler::Error: " << e.what();
      }
    }
  }
  std::printf("%s: %d malformed variants refused with file:line, %d still valid\n", name.c_str(), tally.rejected,
              tally.accepted);
  return tally;
}

std::string xfaceJoy() {
  FapStream s;
  s.fps = 25;
  for (int f = 0; f < 6; ++f) {
    FapFrame frame;
    frame.number = f;
    for (int k : {2, 3, 4, 18, 30, 47}) {
      frame.mask[size_t(k)] = true;
      frame.value[size_t(k)] = 100 * f - 40 * k;
    }
    s.frames.push_back(frame);
  }
  return formatFap(s);
}

}  // namespace

TEST(ParseMessages, FapFilesNameTheLineOfEveryRejection) {
  const std::string valid = xfaceJoy();
  ASSERT_NO_THROW(parseFap(valid, "talk.fap"));
  EXPECT_GE(checkMessages(
                valid, "talk.fap", [](const std::string& t) { parseFap(t, "talk.fap"); }, 80)
                .rejected,
            50);
}

TEST(ParseMessages, FdpFilesNameTheLineOfEveryRejection) {
  FdpFile f;
  for (size_t i = 0; i < 20; ++i) {
    f.points.face[i] = glm::vec3(0.01f * float(i), 1.5f, -0.02f * float(i));
    if (i % 2) f.faceUv[i] = glm::vec2(float(i) / 84.0f, 0.25f);
  }
  const std::string valid = formatFdpFile(f);
  ASSERT_NO_THROW(parseFdpFile(valid, "me.fdp"));
  EXPECT_GE(checkMessages(valid, "me.fdp", [](const std::string& t) { parseFdpFile(t, "me.fdp"); }).rejected, 50);
}

TEST(ParseMessages, ProjectFilesNameTheLineOfEveryRejection) {
  Project p;
  for (const char* name : {"front", "left"}) {
    View v;
    v.name = name;
    v.fdp = "me.fdp";
    v.image = std::string(name) + ".jpg";
    v.imageTranslate = {0.01f, 1.55f};
    v.imageScale = {0.31f, 0.31f};
    v.mask = std::string(name) + "_mask.png";
    v.focalLength = 1.8f;
    p.views.push_back(v);
  }
  const std::string valid = formatFsp(p);
  ASSERT_NO_THROW(parseFsp(valid, "me.fsp"));
  EXPECT_GE(checkMessages(valid, "me.fsp", [](const std::string& t) { parseFsp(t, "me.fsp"); }).rejected, 50);
}

// What a message repeats of its input is cut to about 80 characters with its
// length: a 10 MB token (an id, a number, a key, a word) makes a short message.
TEST(ParseMessages, HugeTokensAreQuotedShort) {
  const std::string huge(10u << 20, '7');
  const auto refusal = [](const std::function<void()>& parse) {
    try {
      parse();
    } catch (const Error& e) {
      return std::string(e.what());
    }
    ADD_FAILURE() << "accepted";
    return std::string();
  };
  const std::vector<std::string> messages = {
      refusal([&] { parseFdpFile("FDP 1.0\n" + huge + " 0 0 0\n", "me.fdp"); }),
      refusal([&] { parseFdpFile("FDP 1.0\n2.1 0 x" + huge + " 0\n", "me.fdp"); }),
      refusal([&] { parseFsp("FaceStyler 1.0\nView \"front\" = { k" + huge + " = 1 }\n", "me.fsp"); }),
      refusal([&] { parseFsp("FaceStyler " + huge + "\n", "me.fsp"); }),
      refusal([&] {
        std::string mask;
        for (int i = 0; i < 68; ++i) mask += i == 2 ? "1 " : "0 ";
        parseFap("2.1 talk 25 1\n" + mask + "\n0 x" + huge + "\n", "t.fap");
      }),
      refusal([&] { throwFileError(ErrorKind::Io, "/" + huge, "cannot be read"); }),
  };
  for (const std::string& m : messages) {
    EXPECT_LT(m.size(), 300u) << m.substr(0, 300);
    EXPECT_NE(m.find(" bytes)"), std::string::npos) << m.substr(0, 300);
  }
  EXPECT_EQ(quoteInput("short"), "'short'");
  EXPECT_EQ(quoteInput(std::string(100, 'a')), "'" + std::string(60, 'a') + "...' (100 bytes)");
  // A UTF-8 character is never cut in two: 'é' is two bytes.
  std::string accents;
  for (int i = 0; i < 50; ++i) accents += "\xC3\xA9";
  EXPECT_EQ(quoteInput(accents), "'" + accents.substr(0, 60) + "...' (100 bytes)");
  EXPECT_EQ(quoteInput("x" + accents).substr(0, 61), "'x" + accents.substr(0, 58) + ".");
}

TEST(ParseMessages, HairFilesNameTheLineOfEveryRejection) {
  const std::string valid = formatHairVrml({makeQuad(1.0f, 1.0f), "hair.png"});
  ASSERT_NO_THROW(parseHairVrml(valid, "hair.wrl"));
  EXPECT_GE(checkMessages(
                valid, "hair.wrl", [](const std::string& t) { parseHairVrml(t, "hair.wrl"); }, 60)
                .rejected,
            50);
}

TEST(ParseMessages, SemanticJsonNamesTheLineOfEveryRejection) {
  HeadSemantics h;
  for (size_t i = 0; i < kFaceFdpCount; ++i) h.fdp[i] = glm::vec3(0.001f * float(i), 1.5f, 0.1f);
  h.eyeCenters = HeadSemantics::EyeCenters{{0.03f, 1.6f, 0.08f}, {-0.03f, 1.6f, 0.08f}};
  const std::string valid = formatSemantics(h);
  ASSERT_NO_THROW(parseSemantics(valid, "head.json"));
  EXPECT_GE(checkMessages(
                valid, "head.json", [](const std::string& t) { parseSemantics(t, "head.json"); }, 80)
                .rejected,
            50);
}

namespace {

// `valid` cut at 30 places and overwritten (8 bytes of 0xA5) at 30 places:
// every refusal is a facestyler::Error that begins with the file's path.
int checkImageMessages(const std::vector<std::byte>& valid, const std::string& ext) {
  const auto dir = std::filesystem::temp_directory_path() / ("facestyler_msg_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::filesystem::path path = dir / ("mutant." + ext);
  int rejected = 0, accepted = 0;
  for (int k = 0; k < 60; ++k) {
    std::vector<std::byte> bytes = valid;
    const size_t at = valid.size() * size_t(k % 30) / 30;
    if (k < 30) bytes.resize(at);
    else
      for (size_t i = at; i < std::min(at + 8, bytes.size()); ++i) bytes[i] = std::byte{0xA5};
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    try {
      loadImage8(path);
      ++accepted;
    } catch (const Error& e) {
      ++rejected;
      EXPECT_EQ(std::string(e.what()).rfind(path.string() + ": ", 0), 0u)
          << ext << " mutation " << k << ": " << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << ext << " mutation " << k << ": not a facestyler::Error: " << e.what();
    }
  }
  std::filesystem::remove_all(dir);
  std::printf("%s: %d damaged files refused naming the file, %d still read\n", ext.c_str(), rejected, accepted);
  return rejected;
}

std::vector<std::byte> fileBytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::vector<std::byte> out;
  for (char c; in.get(c);) out.push_back(std::byte(c));
  return out;
}

}  // namespace

TEST(ParseMessages, DamagedImagesNameTheFileOfEveryRejection) {
  Image8 image(48, 32);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 48; ++x) {
      std::uint8_t* p = image.at(x, y);
      p[0] = std::uint8_t(x * 5), p[1] = std::uint8_t(y * 7), p[2] = std::uint8_t(x * y), p[3] = 255;
    }
  // PNG and JPEG through their own codecs (PNG: every chunk has a CRC, so
  // nearly every mutation is refused); the others through OpenImageIO.
  EXPECT_GE(checkImageMessages(encodeImage(image, "png"), "png"), 50);
  EXPECT_GE(checkImageMessages(encodeImage(image, "jpeg"), "jpg"), 25);
  const auto dir = std::filesystem::temp_directory_path() / ("facestyler_msgsrc_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  for (const char* ext : {"tif", "bmp", "webp", "gif"}) {
    const auto source = dir / (std::string("source.") + ext);
    saveImage(source, image);
    EXPECT_GE(checkImageMessages(fileBytes(source), ext), 25) << ext;
  }
  std::filesystem::remove_all(dir);
}
